// The label editing model: each edit changes exactly the voxels it should, is
// one undo step that puts every voxel back, and is named as the history shows it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "labelling/LabelEditor.h"
#include "support/LabelBlocks.h"

namespace osteon::labelling {
namespace {

// "left" (1) is i in [5, 25), "right" (2) i in [31, 51), both j, k in [5, 25); 1 mm voxels.
LabelledVolume blocks() { return test::twoLabelBlocks(); }

int64_t countOf(const LabelImage& image, uint8_t value) {
  return std::count(image.voxels.begin(), image.voxels.end(), value);
}

// Voxel centres within r of c whose label passes `keep` (a brute-force count,
// independent of the brush code).
template <class Keep>
int64_t countInBall(const LabelImage& image, const Vec3& c, double r, Keep keep) {
  const VolumeGeometry& g = image.geometry;
  int64_t n = 0;
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i)
        n += std::hypot(i - c[0], j - c[1], k - c[2]) <= r && keep(image.at(i, j, k));
  return n;
}

TEST(LabelEditor, APaintedSphereChangesExactlyTheVoxelsInItAndUndoPutsEachBack) {
  LabelEditor editor(blocks());
  const LabelImage before = editor.labels().image;
  const Vec3 centre{27.3, 15, 15};  // across the gap, into both blocks
  const int64_t expected = countInBall(before, centre, 4.5, [](uint8_t l) { return l != 1; });
  auto painted = editor.paint({centre, 4.5, BrushShape::Sphere}, "left");
  ASSERT_TRUE(painted) << painted.error().message;
  EXPECT_EQ(painted->voxels, expected);
  EXPECT_EQ(painted->name, "paint left, " + withThousands(expected) + " voxels");
  EXPECT_EQ(countOf(editor.labels().image, 1), countOf(before, 1) + expected);
  EXPECT_LT(countOf(editor.labels().image, 2), countOf(before, 2));  // painted over the right block too

  const LabelImage painted_image = editor.labels().image;
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.labels().image.voxels, before.voxels);
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(editor.labels().image.voxels, painted_image.voxels);
  EXPECT_FALSE(editor.redo());
}

TEST(LabelEditor, AMaskedStrokePaintsOnlyTheVoxelsTheMaskHolds) {
  LabelEditor editor(blocks());
  const LabelImage before = editor.labels().image;
  const Vec3 centre{27.3, 15, 15};
  const VolumeGeometry& g = before.geometry;
  // The mask holds the voxels with an even i: half the brush, whatever their label.
  const VoxelMask even_i{[&](int64_t v) { return (v % g.size[0]) % 2 == 0; }, "on even columns"};
  auto painted = editor.paint({centre, 4.5, BrushShape::Sphere}, "left", even_i);
  ASSERT_TRUE(painted) << painted.error().message;
  int64_t expected = 0;
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; i += 2)
        expected += std::hypot(i - centre[0], j - centre[1], k - centre[2]) <= 4.5 && before.at(i, j, k) != 1;
  EXPECT_EQ(painted->voxels, expected);
  EXPECT_EQ(painted->name, "paint left on even columns, " + withThousands(expected) + " voxels");
  for (size_t v = 0; v < before.voxels.size(); ++v) {
    if ((static_cast<int64_t>(v) % g.size[0]) % 2 == 1) {
      ASSERT_EQ(editor.labels().image.voxels[v], before.voxels[v]) << v;
    }
  }
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.labels().image.voxels, before.voxels);
}

TEST(LabelEditor, ADraggedStrokeCoversTheSweptDiscAsOneStep) {
  LabelEditor editor(blocks());
  const LabelImage before = editor.labels().image;
  // Across both blocks and the gap along i, in slice k = 15: every voxel centre
  // within 2 mm of the segment (brute force), except those already "right".
  BrushStroke stroke{{6, 10, 15}, 2, BrushShape::Disc, 2};
  stroke.path_lps_mm = {{30, 10, 15}, {50, 10, 15}};
  int64_t expected = 0;
  for (int64_t j = 0; j < before.geometry.size[1]; ++j)
    for (int64_t i = 0; i < before.geometry.size[0]; ++i) {
      const double along = std::clamp(static_cast<double>(i), 6.0, 50.0);
      expected += std::hypot(i - along, j - 10.0) <= 2 && before.at(i, j, 15) != 2;
    }
  auto painted = editor.paint(stroke, "right");
  ASSERT_TRUE(painted) << painted.error().message;
  EXPECT_EQ(painted->voxels, expected);
  EXPECT_EQ(countOf(editor.labels().image, 2), countOf(before, 2) + expected);
  ASSERT_TRUE(editor.undo());  // the whole stroke at once
  EXPECT_EQ(editor.labels().image.voxels, before.voxels);
  EXPECT_FALSE(editor.undo());
}

TEST(LabelEditor, ADiscPaintsOneSliceOnly) {
  LabelEditor editor(blocks());
  auto painted = editor.paint({{28, 15, 12.2}, 2, BrushShape::Disc, 2}, "right");
  ASSERT_TRUE(painted);
  // In slice k = 12: the gap's voxels i in {26 .. 30} within 2 mm of (28, 15), j 13..17.
  int64_t expected = 0;
  for (int64_t j = 13; j <= 17; ++j)
    for (int64_t i = 26; i <= 30; ++i) expected += std::hypot(i - 28.0, j - 15.0) <= 2;
  EXPECT_EQ(painted->voxels, expected);
  for (int64_t k = 0; k < 30; ++k) EXPECT_EQ(editor.labels().image.at(28, 15, k), k == 12 ? 2 : 0) << k;
}

TEST(LabelEditor, EraseOfOneBoneLeavesTheOthers) {
  LabelEditor editor(blocks());
  const LabelImage before = editor.labels().image;
  auto erased = editor.erase({{28, 15, 15}, 6, BrushShape::Sphere}, "right");
  ASSERT_TRUE(erased);
  EXPECT_EQ(countOf(editor.labels().image, 1), countOf(before, 1));
  EXPECT_EQ(countOf(editor.labels().image, 2), countOf(before, 2) - erased->voxels);
  EXPECT_EQ(erased->voxels, countInBall(before, {28, 15, 15}, 6, [](uint8_t l) { return l == 2; }));
  auto any = editor.erase({{28, 15, 15}, 6, BrushShape::Sphere});
  ASSERT_TRUE(any);
  EXPECT_EQ(any->name.rfind("erase, ", 0), 0u);
  EXPECT_EQ(editor.undoCount(), 2u);
}

TEST(LabelEditor, AssigningAPieceMovesThatPieceOnly) {
  LabelledVolume l = blocks();
  for (int64_t k = 5; k < 25; ++k)  // cut the left block in two at i = 15
    for (int64_t j = 5; j < 25; ++j) l.image.at(15, j, k) = 0;
  LabelEditor editor(std::move(l));
  auto assigned = editor.assignPiece({8, 10, 10}, "right");
  ASSERT_TRUE(assigned) << assigned.error().message;
  EXPECT_EQ(assigned->voxels, 10 * 20 * 20);  // i in [5, 15)
  EXPECT_EQ(countOf(editor.labels().image, 1), 9 * 20 * 20);
  EXPECT_EQ(assigned->name, "give a piece of left to right, 4,000 voxels");
  const auto background = editor.assignPiece({0, 0, 0}, "right");
  ASSERT_FALSE(background);
  EXPECT_NE(background.error().message.find("background"), std::string::npos);
}

TEST(LabelEditor, MergeMovesEveryVoxelAndTheBoneLeavesTheListUntilUndone) {
  LabelEditor editor(blocks());
  auto merged = editor.merge("right", "left");
  ASSERT_TRUE(merged);
  EXPECT_EQ(merged->voxels, 20 * 20 * 20);
  EXPECT_EQ(countOf(editor.labels().image, 1), 2 * 20 * 20 * 20);
  EXPECT_EQ(countOf(editor.labels().image, 2), 0);
  EXPECT_FALSE(editor.labels().table.findByName("right"));
  ASSERT_TRUE(editor.undo());
  ASSERT_TRUE(editor.labels().table.findByName("right"));
  EXPECT_EQ(countOf(editor.labels().image, 2), 20 * 20 * 20);
  EXPECT_FALSE(editor.merge("left", "left"));
  EXPECT_FALSE(editor.merge("left", "fibula"));
}

TEST(LabelEditor, ACutAcrossTheBoneSplitsOffTheSmallerSide) {
  LabelEditor editor(blocks());
  // Across the left block at i = 11 (in slice k = 10), from beyond one side to beyond the other.
  auto split = editor.split("left", {11, 2, 10}, {11, 28, 10}, 2, "fragment");
  ASSERT_TRUE(split) << split.error().message;
  const LabelInfo* fragment = editor.labels().table.findByName("fragment");
  ASSERT_TRUE(fragment);
  EXPECT_EQ(fragment->value, 3);
  // The cut's voxels (i = 11, within 0.5 mm) stay with "left", as does the larger side i in [12, 25).
  EXPECT_EQ(split->voxels, 6 * 20 * 20);  // i in [5, 11)
  EXPECT_EQ(countOf(editor.labels().image, 3), 6 * 20 * 20);
  EXPECT_EQ(countOf(editor.labels().image, 1), 14 * 20 * 20);
  EXPECT_EQ(split->name, "split fragment from left, 2,400 voxels");
  ASSERT_TRUE(editor.undo());  // one step: the voxels and the new bone
  EXPECT_FALSE(editor.labels().table.findByName("fragment"));
  EXPECT_EQ(countOf(editor.labels().image, 1), 20 * 20 * 20);
}

TEST(LabelEditor, ACutThatDoesNotCrossTheBoneIsRefusedAndChangesNothing) {
  LabelEditor editor(blocks());
  const LabelImage before = editor.labels().image;
  const auto partial = editor.split("left", {11, 2, 10}, {11, 15, 10}, 2, "fragment");
  ASSERT_FALSE(partial);
  EXPECT_NE(partial.error().message.find("does not separate left"), std::string::npos);
  EXPECT_EQ(editor.labels().image.voxels, before.voxels);
  EXPECT_FALSE(editor.labels().table.findByName("fragment"));
  EXPECT_EQ(editor.undoCount(), 0u);
}

TEST(LabelEditor, NewBonesTakeTheLowestFreeValueAndNamesAreUnique) {
  LabelEditor editor(blocks());
  ASSERT_TRUE(editor.merge("left", "right"));  // frees value 1
  auto added = editor.addBone("patella");
  ASSERT_TRUE(added);
  EXPECT_EQ(editor.labels().table.findByName("patella")->value, 1);
  EXPECT_FALSE(editor.addBone("patella"));
  EXPECT_FALSE(editor.addBone(""));
  EXPECT_FALSE(editor.paint({{0, 0, 0}, 1}, "tibia"));  // no such bone
  EXPECT_EQ(editor.historyNames(),
            (std::vector<std::string>{"merge left into right, 8,000 voxels", "add bone patella"}));
}

TEST(LabelEditor, AnEditThatChangesNothingIsNoStep) {
  LabelEditor editor(blocks());
  auto again = editor.paint({{15, 15, 15}, 3}, "left");  // inside the left block already
  ASSERT_TRUE(again);
  EXPECT_EQ(again->voxels, 0);
  EXPECT_EQ(editor.undoCount(), 0u);
  EXPECT_FALSE(editor.undo());
}

TEST(LabelEditor, UndoStepsHoldAboutOneBytePerChangedVoxel) {
  LabelEditor editor(blocks());
  int64_t changed = 0;
  for (int n = 0; n < 200; ++n) {
    auto s = editor.paint({{5.0 + (n % 50), 15, 15}, 3}, n % 2 ? "left" : "right");
    ASSERT_TRUE(s);
    changed += s->voxels;
  }
  EXPECT_GT(changed, 10000);
  // One byte per changed voxel, plus under 1 KiB a step for its runs and its name;
  // a copy of the labels per step would be 200 × 54,000 bytes.
  EXPECT_LT(editor.historyBytes(), static_cast<size_t>(changed) + 200 * 1024);
}

TEST(LabelEditor, ASegmentationReplacesEveryVoxelAsOneStep) {
  LabelEditor editor(blocks());
  const LabelledVolume before = editor.labels();
  LabelledVolume result = blocks();
  for (uint8_t& v : result.image.voxels) v = v == 2 ? 1 : v == 1 ? 2 : 0;  // the two bones swapped
  result.table.labels = {{1, "tibia", {1, 0, 0}}, {2, "femur", {0, 1, 0}}};
  auto replaced = editor.replaceAll(result, "segment: 2 bones");
  ASSERT_TRUE(replaced);
  EXPECT_EQ(replaced->voxels, 2 * 20 * 20 * 20);
  EXPECT_EQ(replaced->name, "segment: 2 bones, 16,000 voxels");
  EXPECT_EQ(editor.labels().image.voxels, result.image.voxels);
  ASSERT_TRUE(editor.labels().table.findByName("femur"));
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.labels().image.voxels, before.image.voxels);
  EXPECT_TRUE(editor.labels().table.findByName("left"));
  ASSERT_TRUE(editor.redo());
  EXPECT_EQ(editor.labels().image.voxels, result.image.voxels);

  LabelledVolume other = blocks();
  other.image.geometry.spacing_mm = {2, 2, 2};
  EXPECT_FALSE(editor.replaceAll(other, "segment"));
}

TEST(LabelEditor, ThousandsAreSeparated) {
  EXPECT_EQ(withThousands(0), "0");
  EXPECT_EQ(withThousands(999), "999");
  EXPECT_EQ(withThousands(1240), "1,240");
  EXPECT_EQ(withThousands(12345678), "12,345,678");
}

// The distance in mm from voxel (i, j, k) to the box of voxel centres lo..hi (inclusive), 1 mm voxels.
double distanceToBox(int64_t i, int64_t j, int64_t k, const Index3& lo, const Index3& hi) {
  double sum = 0;
  const int64_t at[3] = {i, j, k};
  for (int a = 0; a < 3; ++a) {
    const double d = static_cast<double>(std::max<int64_t>({0, lo[a] - at[a], at[a] - hi[a]}));
    sum += d * d;
  }
  return std::sqrt(sum);
}

TEST(LabelEditor, AMarginShrinksOrGrowsTheBoneByItsDistanceAndUndoPutsItBack) {
  LabelEditor editor(blocks());
  const LabelImage before = editor.labels().image;
  // Shrunk by 1 mm: the face layer goes (an edge's diagonal neighbour is √2 away), 20³ → 18³.
  auto shrunk = editor.margin("left", -1);
  ASSERT_TRUE(shrunk) << shrunk.error().message;
  EXPECT_EQ(countOf(editor.labels().image, 1), 18 * 18 * 18);
  EXPECT_EQ(shrunk->voxels, 20 * 20 * 20 - 18 * 18 * 18);
  EXPECT_EQ(shrunk->name, "margin left -1 mm: 2,168 voxels lost");
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.labels().image.voxels, before.voxels);
  // Grown by 2.5 mm: exactly the background within 2.5 mm of the block.
  int64_t expected = 0;
  for (int64_t k = 0; k < 30; ++k)
    for (int64_t j = 0; j < 30; ++j)
      for (int64_t i = 0; i < 60; ++i) {
        const double d = distanceToBox(i, j, k, {5, 5, 5}, {24, 24, 24});
        expected += d > 0 && d <= 2.5 && before.at(i, j, k) == 0;
      }
  auto grown = editor.margin("left", 2.5);
  ASSERT_TRUE(grown) << grown.error().message;
  EXPECT_EQ(grown->voxels, expected);
  EXPECT_EQ(countOf(editor.labels().image, 1), 20 * 20 * 20 + expected);
  // Grown far: into the gap, never into the other bone.
  ASSERT_TRUE(editor.margin("left", 8));
  EXPECT_EQ(countOf(editor.labels().image, 2), countOf(before, 2));
  EXPECT_EQ(editor.labels().image.at(30, 15, 15), 1);
  EXPECT_FALSE(editor.margin("left", 0));
  EXPECT_FALSE(editor.margin("nobody", 1));
}

}  // namespace
}  // namespace osteon::labelling
