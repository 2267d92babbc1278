#include "labelling/BrushMasks.h"

#include <algorithm>

namespace osteon::labelling {
namespace {

// The threshold brush: the voxels whose CT value, as the studio shows it, lies in the range.
VoxelMask withinHuRange(const MaskInputs& in, const std::array<int, 2>& range) {
  const int lower = range[0], upper = range[1];
  return {[&hu = in.ct.voxels, lower, upper](int64_t v) {
            const int16_t at = hu[static_cast<size_t>(v)];
            return at >= lower && at <= upper;
          },
          "within " + std::to_string(lower) + " … " + std::to_string(upper) + " HU"};
}

// The background and the painted bone's own voxels: another bone's stay its own.
VoxelMask sparingOtherBones(const MaskInputs& in, const std::array<int, 2>&) {
  const LabelInfo* painted = in.labels.table.findByName(in.bone);
  const uint8_t own = painted ? painted->value : 0;
  return {[&labels = in.labels.image.voxels, own](int64_t v) {
            const uint8_t at = labels[static_cast<size_t>(v)];
            return at == 0 || at == own;
          },
          "sparing other bones"};
}

}  // namespace

const std::vector<BrushMaskRow>& brushMaskRows() {
  static const std::vector<BrushMaskRow> rows = {
      {"hu_range",
       "threshold brush",
       "paint changes only the voxels whose HU lie in the range (3D Slicer's masked painting)",
       MaskValue::IntRange,
       "HU",
       {-1024, 3071},
       {200, 3071},
       5,
       withinHuRange},
      {"spare_other_bones",
       "spare other bones",
       "paint changes only the background and the current bone: other bones keep their voxels (3D Slicer's "
       "'modify other segments: none')",
       MaskValue::Flag,
       "",
       {0, 0},
       {0, 0},
       1,
       sparingOtherBones},
  };
  return rows;
}

const BrushMaskRow* brushMaskRow(const std::string& key) {
  const auto& rows = brushMaskRows();
  const auto found = std::find_if(rows.begin(), rows.end(), [&](const BrushMaskRow& r) { return key == r.key; });
  return found == rows.end() ? nullptr : &*found;
}

VoxelMask combinedMask(const BrushMaskUses& uses, const MaskInputs& inputs) {
  std::vector<VoxelMask> masks;
  for (const BrushMaskRow& row : brushMaskRows())
    if (const auto use = uses.find(row.key); use != uses.end()) masks.push_back(row.make(inputs, use->second));
  if (masks.empty()) return {};
  if (masks.size() == 1) return masks.front();
  VoxelMask all;
  for (const VoxelMask& m : masks) all.name += (all.name.empty() ? "" : ", ") + m.name;
  all.holds = [masks](int64_t v) {
    return std::all_of(masks.begin(), masks.end(), [v](const VoxelMask& m) { return m.holds(v); });
  };
  return all;
}

}  // namespace osteon::labelling
