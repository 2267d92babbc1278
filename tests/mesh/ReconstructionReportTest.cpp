// Table 1's refusals (Table 1 on the phantom: SegmentedPhantomMeshesTest.cpp).
#include <gtest/gtest.h>

#include "mesh/ReconstructionReport.h"

namespace osteon::mesh {
namespace {

TEST(ReconstructionReport, RefusesLabelsOnAnotherGrid) {
  VolumeGeometry g;
  g.size = {4, 4, 4};
  CtVolume ct(g);
  LabelledVolume labels;
  g.size = {4, 4, 5};
  labels.image = LabelImage(g);
  EXPECT_FALSE(makeReconstructionReport(ct, labels, 500, {}).ok());
}

}  // namespace
}  // namespace osteon::mesh
