#pragma once
// The brush's masks: which voxels a paint stroke may change, as 3D Slicer's
// masking limits its effects (an intensity range, an editable area). Each mask is
// one row — the paint step's script key that turns it on, what the studio's panel
// shows for it, and how it is made — so a new mask is a row in BrushMasks.cpp and
// nothing else: the script format, the session and the panel read the table.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "common/LabelTable.h"
#include "common/Volume.h"
#include "labelling/Brush.h"

namespace osteon::labelling {

// What a mask is made from: the CT as the studio shows it, the labels before the
// stroke, and the bone painted.
struct MaskInputs {
  const CtVolume& ct;
  const LabelledVolume& labels;
  const std::string& bone;
};

enum class MaskValue {
  Flag,      // the key's value is `true`
  IntRange,  // [lower, upper], whole numbers within the row's limits
};

struct BrushMaskRow {
  const char* key;    // the paint step's key: "hu_range"
  const char* label;  // the panel's checkbox: "threshold brush"
  const char* help;   // the checkbox's tooltip
  MaskValue value = MaskValue::Flag;
  const char* unit = "";             // IntRange: "HU", also the range's label in the panel
  std::array<int, 2> limits{0, 0};   // IntRange: the lowest and highest value allowed
  std::array<int, 2> initial{0, 0};  // IntRange: the panel's range before the user moves it
  int panel_step = 1;                // IntRange: how much a pixel of drag moves the range in the panel
  // The mask for `range` (a Flag's is {0, 0}).
  VoxelMask (*make)(const MaskInputs& inputs, const std::array<int, 2>& range) = nullptr;
};

const std::vector<BrushMaskRow>& brushMaskRows();
const BrushMaskRow* brushMaskRow(const std::string& key);  // nullptr when no mask has that key

// The masks a paint step turned on: each row's key with its range ({0, 0} for a flag).
using BrushMaskUses = std::map<std::string, std::array<int, 2>>;

// A mask that holds where every mask of `uses` holds, named after them all
// ("within 200 … 1900 HU"); unset (every voxel) when `uses` is empty.
VoxelMask combinedMask(const BrushMaskUses& uses, const MaskInputs& inputs);

}  // namespace osteon::labelling
