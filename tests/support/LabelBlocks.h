#pragma once
// A label volume of two boxes side by side, for viewer and render tests.

#include "common/LabelTable.h"

namespace osteon::test {

// 60 × 30 × 30 voxels of 1 mm at the origin: "left" (value 1) fills i in [5, 25),
// "right" (value 2) i in [31, 51), both j and k in [5, 25). Their meshes face each
// other across x = 24.5 and x = 30.5: 6 mm apart.
inline LabelledVolume twoLabelBlocks() {
  VolumeGeometry g;
  g.size = {60, 30, 30};
  LabelledVolume l;
  l.image = LabelImage(g, 0);
  for (int64_t k = 5; k < 25; ++k)
    for (int64_t j = 5; j < 25; ++j)
      for (int64_t i = 5; i < 51; ++i) l.image.at(i, j, k) = i < 25 ? 1 : i >= 31 ? 2 : 0;
  l.table.labels = {{1, "left", {0.945, 0.839, 0.569}}, {2, "right", {0.435, 0.722, 0.824}}};
  return l;
}

}  // namespace osteon::test
