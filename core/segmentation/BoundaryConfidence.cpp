#include "segmentation/BoundaryConfidence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "common/DistanceTransform.h"

namespace osteon::segmentation {
namespace {

// Each voxel's bone by name index (0 = none) under the names of `base`.
std::vector<uint16_t> boneIndexOf(const LabelledVolume& labels, const std::map<std::string, uint16_t>& index_of) {
  std::vector<uint16_t> by_value(256, 0);
  for (const LabelInfo& info : labels.table.labels) {
    const auto at = index_of.find(info.name);
    if (at != index_of.end()) by_value[info.value] = at->second;
  }
  std::vector<uint16_t> out(labels.image.voxels.size());
  for (size_t v = 0; v < out.size(); ++v) out[v] = by_value[labels.image.voxels[v]];
  return out;
}

// The seeds of `bones`, each moved to the nearest voxel of its bone's label in
// `labels` that lies at least `distance_mm` from it and 2 mm inside the label (or
// as deep as the label allows); a seed whose bone has no such voxel stays.
std::vector<BoneSeeds> seedsMoved(const std::vector<BoneSeeds>& bones, const LabelledVolume& labels,
                                  double distance_mm) {
  const VolumeGeometry& g = labels.image.geometry;
  auto lpsOf = [&](int64_t v) {
    const Index3 i = g.indexOf(v);
    return g.indexToLps({static_cast<double>(i[0]), static_cast<double>(i[1]), static_cast<double>(i[2])});
  };
  std::vector<BoneSeeds> moved = bones;
  for (BoneSeeds& bone : moved) {
    const LabelInfo* info = labels.table.findByName(bone.name);
    if (!info) continue;
    std::vector<int64_t> voxels;
    for (size_t v = 0; v < labels.image.voxels.size(); ++v)
      if (labels.image.voxels[v] == info->value) voxels.push_back(static_cast<int64_t>(v));
    if (voxels.empty()) continue;
    const std::vector<float> depth2 = squaredDepthInRegion(g, voxels);
    const float inside2 = std::min(4.0f, *std::max_element(depth2.begin(), depth2.end()));
    for (Vec3& seed : bone.points_lps_mm) {
      double nearest = std::numeric_limits<double>::infinity();
      Vec3 to = seed;
      for (size_t n = 0; n < voxels.size(); ++n) {
        if (depth2[n] < inside2) continue;
        const Vec3 at = lpsOf(voxels[n]);
        const double d = norm(at - seed);
        if (d >= distance_mm && d < nearest) nearest = d, to = at;
      }
      seed = to;
    }
  }
  return moved;
}

}  // namespace

BoundaryConfidence boundaryConfidence(const PreparedCt& ct, const std::vector<BoneSeeds>& bones,
                                      const SegmentationParams& params, const SegmentationResult& base,
                                      const ProgressFn& progress) {
  const ConfidenceOptions& options = params.confidence;
  std::map<std::string, uint16_t> index_of;
  BoundaryConfidence out;
  for (const LabelInfo& info : base.labels.table.labels) {
    index_of.emplace(info.name, static_cast<uint16_t>(index_of.size() + 1));
    out.bones.push_back({info.name, 0.0});
  }
  constexpr uint16_t kRefused = 0xffff;  // a refused run's voxels: no bone's, and not "none" either
  const std::vector<uint16_t> own = boneIndexOf(base.labels, index_of);
  std::vector<std::vector<uint16_t>> labels{own};  // every run's, the run's own first
  const double soft_tissue = ct.thresholds ? ct.thresholds->soft_tissue_hu : 40.0;
  out.delta_hu =
      std::max(1, static_cast<int>(std::lround(options.delta_fraction * (base.bone_hu.lower - soft_tissue))));
  // The runs: the threshold down and up (the seeds as given), then the seeds
  // moved (the thresholds as the run used them).
  struct Run {
    SegmentationParams params;
    std::vector<BoneSeeds> seeds;
  };
  std::vector<Run> runs;
  for (const int delta : {-out.delta_hu, out.delta_hu}) {
    SegmentationParams moved = params;
    moved.thresholds = ThresholdMode::Fixed;
    moved.bone_hu.lower = base.bone_hu.lower + delta;
    moved.cortical_hu.lower = std::max(base.cortical_hu.lower + delta, moved.bone_hu.lower);
    runs.push_back({moved, bones});
  }
  for (int n = 1; n <= options.seed_moves; ++n) {
    SegmentationParams same = params;
    same.thresholds = ThresholdMode::Fixed;
    same.bone_hu = base.bone_hu;
    same.cortical_hu = base.cortical_hu;
    runs.push_back({same, seedsMoved(bones, base.labels, n * options.seed_move_mm)});
  }
  for (const Run& r : runs) {
    report(progress, "segmenting again", static_cast<double>(&r - runs.data()) / static_cast<double>(runs.size()));
    const Expected<SegmentationResult> run = segmentFromSeeds(ct, r.seeds, r.params);
    if (run) {
      labels.push_back(boneIndexOf(run->labels, index_of));
    } else {
      std::vector<uint16_t> refused(own.size(), 0);
      for (size_t v = 0; v < own.size(); ++v)
        if (own[v] != 0) refused[v] = kRefused;
      labels.push_back(std::move(refused));
    }
  }
  out.runs = static_cast<int>(labels.size());
  std::vector<int64_t> in_all(out.bones.size() + 1, 0), in_any(out.bones.size() + 1, 0);
  out.percent = Volume<uint8_t>(base.labels.image.geometry, 100);
  for (size_t v = 0; v < own.size(); ++v) {
    int agreeing = 0;
    for (const std::vector<uint16_t>& l : labels) agreeing += l[v] == own[v];
    out.percent.voxels[v] = static_cast<uint8_t>((100 * agreeing + out.runs / 2) / out.runs);
    if (agreeing == out.runs && own[v] != 0) ++in_all[own[v]];
    for (size_t r = 0; r < labels.size(); ++r) {  // each bone some run gives the voxel, once
      const uint16_t b = labels[r][v];
      if (b == 0 || b == kRefused) continue;
      bool first = true;
      for (size_t q = 0; q < r; ++q) first = first && labels[q][v] != b;
      if (first) ++in_any[b];
    }
  }
  for (size_t b = 0; b < out.bones.size(); ++b)
    out.bones[b].score = in_any[b + 1] ? static_cast<double>(in_all[b + 1]) / static_cast<double>(in_any[b + 1]) : 0.0;
  return out;
}

}  // namespace osteon::segmentation
