#pragma once
// Label values with their bone names and display colours.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/Volume.h"

namespace osteon {

// Display colour, each channel in [0, 1].
using Rgb = std::array<double, 3>;

struct LabelInfo {
  uint8_t value = 0;  // voxel value in the label image; never 0 (background)
  std::string name;   // bone name, e.g. "femur"
  Rgb color{1, 1, 1};
};

// Notes that travel with a label (3D Slicer segment tags), e.g.
// {"Osteon.Flags", "reaches-border"}; keys and values without '|' or ':'.
using LabelTags = std::vector<std::pair<std::string, std::string>>;

struct LabelTable {
  std::vector<LabelInfo> labels;      // in ascending order of value
  std::map<uint8_t, LabelTags> tags;  // by label value; labels without notes have none

  const LabelInfo* findByValue(uint8_t value) const;
  const LabelInfo* findByName(const std::string& name) const;
};

// A colour for the n-th label (n from 0) when a file brings none.
Rgb defaultLabelColor(size_t n);

struct LabelledVolume {
  LabelImage image;
  LabelTable table;
};

// Voxel counts per label value (index = value), 256 entries.
std::vector<int64_t> countLabels(const LabelImage& image);

}  // namespace osteon
