// The shared 134-slice abdominal CT (../shared/data/ct-abdomen-pancreas-512x512x134,
// CC BY 4.0; see its LICENSE and CITATION), --auto with default parameters,
// segmented once per process (ONE_PROCESS in tests/CMakeLists.txt): the lumbar
// vertebral bodies are filled although their cortical rings read below the
// 500 HU threshold, and the aorta beside them stays out; and the meshes of bones
// that touch (vertebrae, ribs, pelvis) never cross at rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "common/DistanceTransform.h"
#include "io/VolumeIO.h"
#include "mesh/ReconstructionReport.h"
#include "segmentation/Segmenter.h"
#include "support/MeshesAtRest.h"
#include "support/SharedData.h"
#include "support/VolumeChecks.h"

namespace osteon::segmentation {
namespace {

// Bone for this measurement: smoothed HU at or above 200 (the bodies' trabecular
// bone reads 250–300 in this scan), connected to a label; each such voxel is
// given to the label that reaches it first.
constexpr int kBoneHu = 200;
// A vertebral body: what an opening with a disc of this radius keeps of its
// vertebra in a slice (the pedicles, laminae and processes are narrower), mm.
constexpr double kBodyRadiusMm = 8.0;

std::vector<uint8_t> boneOwners(const LabelImage& labels, const CtVolume& hu) {
  const VolumeGeometry& g = labels.geometry;
  std::vector<uint8_t> owner = labels.voxels;
  std::vector<int64_t> front;
  for (size_t v = 0; v < owner.size(); ++v)
    if (owner[v] != 0) front.push_back(static_cast<int64_t>(v));
  const int64_t w = g.size[0], h = g.size[1], slice = w * h;
  for (size_t n = 0; n < front.size(); ++n) {
    const int64_t v = front[n], x = v % w, y = (v / w) % h, z = v / slice;
    const int64_t next[6] = {x > 0 ? v - 1 : -1,     x + 1 < w ? v + 1 : -1, y > 0 ? v - w : -1,
                             y + 1 < h ? v + w : -1, z > 0 ? v - slice : -1, z + 1 < g.size[2] ? v + slice : -1};
    for (int64_t q : next) {
      if (q < 0 || owner[static_cast<size_t>(q)] != 0 || hu.voxels[static_cast<size_t>(q)] < kBoneHu) continue;
      owner[static_cast<size_t>(q)] = owner[static_cast<size_t>(v)];
      front.push_back(q);
    }
  }
  return owner;
}

// The largest 4-connected piece of `mask` (w × h).
std::vector<uint8_t> largestPiece(const std::vector<uint8_t>& mask, int64_t w, int64_t h) {
  VolumeGeometry slice;
  slice.size = {w, h, 1};
  int32_t count = 0;
  const std::vector<int32_t> piece = test::labelComponents(slice, std::vector<bool>(mask.begin(), mask.end()), count);
  std::vector<int64_t> size(static_cast<size_t>(count) + 1, 0);
  for (int32_t p : piece) ++size[static_cast<size_t>(p)];
  size[0] = 0;
  const int32_t largest = static_cast<int32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<uint8_t> out(mask.size(), 0);
  for (size_t p = 0; p < out.size(); ++p) out[p] = largest != 0 && piece[p] == largest;
  return out;
}

struct BodyFill {
  int64_t body = 0;    // voxels of the vertebral body, one voxel in from its outline
  int64_t filled = 0;  // of them, labelled with the vertebra's label
};

// Per slice: the label's bone, opened with a disc of kBodyRadiusMm (its largest
// piece), less its outline's voxels (partial volume).
BodyFill measureBody(const LabelImage& labels, const std::vector<uint8_t>& owner, uint8_t label) {
  const VolumeGeometry& g = labels.geometry;
  const int64_t w = g.size[0], h = g.size[1];
  const double r2 = kBodyRadiusMm * kBodyRadiusMm;
  BodyFill fill;
  for (int64_t k = 0; k < g.size[2]; ++k) {
    std::vector<uint8_t> cell(static_cast<size_t>(w * h));
    bool any = false;
    for (int64_t p = 0; p < w * h; ++p) {
      cell[static_cast<size_t>(p)] = owner[static_cast<size_t>(k * w * h + p)] == label;
      any |= cell[static_cast<size_t>(p)] != 0;
    }
    if (!any) continue;
    const std::vector<float> depth = squaredDistanceInSlice(cell.data(), w, h, g.spacing_mm[0], g.spacing_mm[1]);
    std::vector<uint8_t> core(cell.size());
    for (size_t p = 0; p < core.size(); ++p) core[p] = depth[p] >= r2;
    const std::vector<uint8_t> big = largestPiece(core, w, h);
    std::vector<uint8_t> away(cell.size());
    for (size_t p = 0; p < away.size(); ++p) away[p] = !big[p];
    const std::vector<float> to_core = squaredDistanceInSlice(away.data(), w, h, g.spacing_mm[0], g.spacing_mm[1]);
    std::vector<uint8_t> body(cell.size());
    for (size_t p = 0; p < body.size(); ++p) body[p] = cell[p] && to_core[p] < r2;
    for (int64_t y = 1; y + 1 < h; ++y)
      for (int64_t x = 1; x + 1 < w; ++x) {
        const size_t p = static_cast<size_t>(y * w + x);
        if (!body[p] || !body[p - 1] || !body[p + 1] || !body[p - static_cast<size_t>(w)] ||
            !body[p + static_cast<size_t>(w)])
          continue;
        ++fill.body;
        fill.filled += labels.voxels[static_cast<size_t>(k * w * h) + p] == label;
      }
  }
  return fill;
}

struct AutomaticBones {
  CtVolume ct;
  PreparedCt prepared;
  SegmentationResult result;
};

// The real CT segmented with automatic seeds, once; nullptr (and a failure) when
// it cannot be.
const AutomaticBones* automaticBones(const std::filesystem::path& folder) {
  static std::unique_ptr<AutomaticBones> made;
  if (made) return made.get();
  auto ct = io::readCtVolume(folder);
  EXPECT_TRUE(ct.ok()) << ct.error().message;
  if (!ct) return nullptr;
  const SegmentationParams params;  // the defaults
  auto prepared = prepareCt(ct->volume, params);
  EXPECT_TRUE(prepared.ok());
  if (!prepared) return nullptr;
  auto result = segmentAutomatically(*prepared, params);
  EXPECT_TRUE(result.ok()) << result.error().message;
  if (!result) return nullptr;
  made =
      std::make_unique<AutomaticBones>(AutomaticBones{std::move(ct->volume), std::move(*prepared), std::move(*result)});
  return made.get();
}

TEST(RealCtAutomaticBones, FillTheLumbarBodiesAndLeaveTheAortaOut) {
  OSTEON_REQUIRE_REAL_CT(folder);
  const AutomaticBones* bones = automaticBones(folder);
  ASSERT_NE(bones, nullptr);
  const PreparedCt* prepared = &bones->prepared;
  const SegmentationResult* result = &bones->result;
  const LabelImage& labels = result->labels.image;
  const VolumeGeometry& g = labels.geometry;

  // The lumbar vertebrae: labels centred within 27 mm of the spine's axis (x = 6 mm
  // in this scan) between z = 165 and 330 mm (L5 to L1, read off its sagittal view).
  std::map<uint8_t, Vec3> sum;
  std::map<uint8_t, int64_t> count;
  for (size_t v = 0; v < labels.voxels.size(); ++v) {
    const uint8_t l = labels.voxels[v];
    if (l == 0) continue;
    const Index3 i = g.indexOf(static_cast<int64_t>(v));
    sum[l] = sum[l] + g.indexToLps({static_cast<double>(i[0]), static_cast<double>(i[1]), static_cast<double>(i[2])});
    ++count[l];
  }
  const std::vector<uint8_t> owner = boneOwners(labels, prepared->smoothed);
  int lumbar = 0;
  double lowest = 1;
  for (const auto& [label, total] : sum) {
    const Vec3 centre = (1.0 / static_cast<double>(count[label])) * total;
    if (std::abs(centre[0] - 6) > 27 || centre[2] < 165 || centre[2] > 330) continue;
    ++lumbar;
    const BodyFill fill = measureBody(labels, owner, label);
    ASSERT_GT(fill.body, 1000) << "label " << int(label);
    const double fraction = static_cast<double>(fill.filled) / static_cast<double>(fill.body);
    std::printf("vertebra at z = %.0f mm (label %d): body %.3f filled\n", centre[2], label, fraction);
    RecordProperty("body_filled_z" + std::to_string(static_cast<int>(centre[2])), std::to_string(fraction));
    lowest = std::min(lowest, fraction);
  }
  EXPECT_EQ(lumbar, 5) << "L1 to L5, each a label of its own";
  EXPECT_GE(lowest, 0.95);

  // The abdominal aorta (contrast, 150–195 HU, 13–21 mm wide) in front of the spine:
  // its centre, read off the CT every 4th slice from z = 218 to 302 mm.
  const Vec3 aorta[] = {{12.5, 78.0, 217.9}, {13.9, 79.7, 229.9}, {16.0, 82.3, 241.9}, {17.6, 86.2, 253.9},
                        {19.9, 90.4, 265.9}, {22.0, 94.3, 277.9}, {23.7, 92.3, 289.9}, {24.5, 98.7, 301.9}};
  for (const Vec3& centre : aorta) {
    const Index3 c = nearestVoxel(g, centre);
    int64_t labelled = 0;
    for (int64_t j = c[1] - 8; j <= c[1] + 8; ++j)
      for (int64_t i = c[0] - 8; i <= c[0] + 8; ++i) {
        const Vec3 p = g.indexToLps({static_cast<double>(i), static_cast<double>(j), static_cast<double>(c[2])});
        if (std::hypot(p[0] - centre[0], p[1] - centre[1]) <= 6.0) labelled += labels.at(i, j, c[2]) != 0;
      }
    EXPECT_EQ(labelled, 0) << "the aorta at z = " << centre[2] << " mm";
  }
}

// What `osteon segment --auto` gives on this CT (the same calls, shared with the
// tests above instead of segmenting the CT a second time in a CLI test).
TEST(RealCtAutomaticBones, EveryBoneIsOnePieceInThePatientAndTheSpineAndPelvisAreFound) {
  OSTEON_REQUIRE_REAL_CT(folder);
  const AutomaticBones* bones = automaticBones(folder);
  ASSERT_NE(bones, nullptr);
  const CtVolume& hu = bones->ct;
  const LabelledVolume& labels = bones->result.labels;
  const LabelImage& image = labels.image;
  const VolumeGeometry& g = image.geometry;
  ASSERT_GE(labels.table.labels.size(), 3u);

  // The patient: the largest 6-connected 3D piece above -300 HU. The table and
  // its cushion are apart from it; every bone voxel must be in it.
  std::vector<bool> tissue(hu.voxels.size());
  for (size_t v = 0; v < tissue.size(); ++v) tissue[v] = hu.voxels[v] > -300;
  int32_t pieces = 0;
  const std::vector<int32_t> piece = test::labelComponents(g, tissue, pieces);
  std::vector<int64_t> piece_size(static_cast<size_t>(pieces) + 1, 0);
  for (int32_t p : piece) ++piece_size[static_cast<size_t>(p)];
  piece_size[0] = 0;
  const int32_t patient =
      static_cast<int32_t>(std::max_element(piece_size.begin(), piece_size.end()) - piece_size.begin());
  int64_t outside = 0;
  for (size_t v = 0; v < image.voxels.size(); ++v) outside += image.voxels[v] != 0 && piece[v] != patient;
  EXPECT_EQ(outside, 0);

  for (const LabelInfo& l : labels.table.labels) {
    const LabelImage crop = test::cropAroundLabel(image, l.value);
    EXPECT_EQ(test::countComponents(crop, [](uint8_t v) { return v == 1; }), 1) << l.name;
    EXPECT_EQ(test::countCavities(crop, 1), 0) << l.name;
  }

  // Spine near the midline (x = 0 mm) in the lumbar slices; iliac wings more
  // than 60 mm to each side in the lowest 25 slices (the pelvis).
  double spine_ml = 0, right_ilium_ml = 0, left_ilium_ml = 0;
  const double voxel_ml = g.voxelVolumeMm3() / 1000.0;
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i) {
        if (image.at(i, j, k) == 0) continue;
        const double x = g.indexToLps({static_cast<double>(i), static_cast<double>(j), static_cast<double>(k)})[0];
        if (k >= 30 && k <= 60 && std::abs(x) < 30) spine_ml += voxel_ml;
        if (k < 25 && x < -60) right_ilium_ml += voxel_ml;
        if (k < 25 && x > 60) left_ilium_ml += voxel_ml;
      }
  EXPECT_GT(spine_ml, 20.0);
  EXPECT_GT(right_ilium_ml, 20.0);
  EXPECT_GT(left_ilium_ml, 20.0);
  RecordProperty("spine_ml", std::to_string(spine_ml));
  RecordProperty("ilium_ml", std::to_string(right_ilium_ml) + "," + std::to_string(left_ilium_ml));
}

// Table 1 on the real CT: fewer triangles than the direct isosurface at 500 HU,
// although the bones hold more than it sees (the vertebral bodies and the ilia's
// dim parts, all below 500 HU); every finished mesh closed and in one piece.
TEST(RealCtAutomaticBones, NeedFewerTrianglesThanTheRawCtIsosurfaced) {
  OSTEON_REQUIRE_REAL_CT(folder);
  const AutomaticBones* bones = automaticBones(folder);
  ASSERT_NE(bones, nullptr);
  auto report = mesh::makeReconstructionReport(bones->ct, bones->result.labels, 500.0f, mesh::BoneMeshParams{});
  ASSERT_TRUE(report.ok()) << report.error().message;
  ASSERT_EQ(report->bones.size(), bones->result.labels.table.labels.size());
  for (const mesh::BoneReport& b : report->bones) {
    EXPECT_TRUE(b.finished.watertight()) << b.name;
    EXPECT_EQ(b.finished.components, 1) << b.name;
  }
  EXPECT_GT(report->finished_reduction_pct, 40.0);
  RecordProperty("real_ct_reduction_pct", std::to_string(report->finished_reduction_pct));
}

// Bones whose labels touch (every voxel belongs to one bone) were smoothed each on
// its own and crossed: mesh/OwnSide.h keeps each on its own side. At 3 mm slices the
// marching cubes cut the slices' corners (a thin rib's mesh held 19 % less than its
// voxels): mesh/KeepVolume.h gives each mesh its voxels' volume back.
TEST(RealCtAutomaticBones, MeshesOfTouchingBonesNeverCrossAtRest) {
  OSTEON_REQUIRE_REAL_CT(folder);
  const AutomaticBones* bones = automaticBones(folder);
  ASSERT_NE(bones, nullptr);
  for (double ratio : {0.2, 1.0})
    test::expectNoCrossingAtRest(bones->result.labels, ratio, "the real CT, automatic seeds");
}

// A teacher seeds two lumbar vertebrae alone, one click in each body (L3 and L4,
// read off the scan's sagittal view). The 3D method gives each about one vertebra:
// at most 1.5 times the automatic labelling's vertebra that its seed lies in, and
// hardly a voxel of any other automatic bone; the unseeded spine, ribs and pelvis
// stay unlabelled. (The paper's path, the default, gave them the whole skeleton:
// 1,610 and 766 mL; docs/segmentation.md.)
TEST(RealCtAutomaticBones, TwoSeededVertebraeTakeNoUnseededBoneWithTheThreeDMethod) {
  OSTEON_REQUIRE_REAL_CT(folder);
  const AutomaticBones* bones = automaticBones(folder);
  ASSERT_NE(bones, nullptr);
  const LabelImage& automatic = bones->result.labels.image;
  const VolumeGeometry& g = automatic.geometry;
  const std::vector<BoneSeeds> seeds = {{"L3", {{9.6, 114.1, 250.9}}, std::nullopt, {}},
                                        {"L4", {{6.4, 109.7, 217.9}}, std::nullopt, {}}};
  SegmentationParams params;
  params.method = SegmentationMethod::Watershed;
  auto result = segmentFromSeeds(bones->prepared, seeds, params);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const LabelImage& two = result->labels.image;
  for (uint8_t label : {uint8_t{1}, uint8_t{2}}) {
    const std::string& name = seeds[label - 1].name;
    const Index3 at = nearestVoxel(g, seeds[label - 1].points_lps_mm.front());
    const uint8_t own = automatic.voxels[static_cast<size_t>(g.offset(at[0], at[1], at[2]))];
    ASSERT_NE(own, 0) << name << "'s seed lies in no automatic bone";
    int64_t voxels = 0, own_voxels = 0, others = 0;
    std::map<uint8_t, int64_t> automatic_size;
    for (size_t v = 0; v < two.voxels.size(); ++v) {
      ++automatic_size[automatic.voxels[v]];
      if (two.voxels[v] != label) continue;
      ++voxels;
      const uint8_t a = automatic.voxels[v];
      own_voxels += a == own;
      others += a != 0 && a != own;
    }
    std::printf("%s: %lld voxels (the automatic vertebra its seed lies in: %lld); %lld of another automatic bone\n",
                name.c_str(), static_cast<long long>(voxels), static_cast<long long>(automatic_size[own]),
                static_cast<long long>(others));
    EXPECT_GT(own_voxels, automatic_size[own] / 2) << name << " is not its vertebra";
    EXPECT_LE(voxels, 1.5 * automatic_size[own]) << name << " swallowed more than its vertebra";
    EXPECT_LT(others, voxels / 5) << name << " took much of other bones";
  }
}

}  // namespace
}  // namespace osteon::segmentation
