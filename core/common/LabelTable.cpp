#include "common/LabelTable.h"

namespace osteon {

const LabelInfo* LabelTable::findByValue(uint8_t value) const {
  for (const LabelInfo& l : labels)
    if (l.value == value) return &l;
  return nullptr;
}

const LabelInfo* LabelTable::findByName(const std::string& name) const {
  for (const LabelInfo& l : labels)
    if (l.name == name) return &l;
  return nullptr;
}

Rgb defaultLabelColor(size_t n) {
  // Well separated hues, in the spirit of 3D Slicer's generic anatomy colours, none
  // of them like the studio's candidate yellow or discarded grey (the eighth and
  // eleventh were a chartreuse and a straw yellow: accepted seeds of those bones
  // looked like candidates).
  static constexpr Rgb kPalette[] = {
      {0.945, 0.839, 0.569}, {0.502, 0.682, 0.502}, {0.847, 0.396, 0.310}, {0.435, 0.722, 0.824},
      {0.867, 0.510, 0.396}, {0.565, 0.933, 0.565}, {0.753, 0.408, 0.690}, {0.250, 0.400, 0.750},
      {0.306, 0.247, 0.000}, {1.000, 0.980, 0.863}, {0.960, 0.650, 0.250}, {0.784, 0.784, 0.922},
  };
  return kPalette[n % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

std::vector<int64_t> countLabels(const LabelImage& image) {
  std::vector<int64_t> counts(256, 0);
  for (uint8_t v : image.voxels) ++counts[v];
  return counts;
}

}  // namespace osteon
