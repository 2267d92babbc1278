#include "segmentation/Segmenter.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "common/Parallel.h"
#include "common/Text.h"
#include "segmentation/BodyMask.h"
#include "segmentation/BoneChecks.h"
#include "segmentation/BoneStructures.h"
#include "segmentation/ContourFilling.h"
#include "segmentation/DimBoneEdges.h"
#include "segmentation/EscapedRays.h"
#include "segmentation/FilledBoneMask.h"
#include "segmentation/LabelCleanup.h"
#include "segmentation/NearBrightBone.h"
#include "segmentation/SeedGrouping.h"
#include "segmentation/SeedPlacement.h"
#include "segmentation/SeedPropagation.h"
#include "segmentation/Smoothing.h"
#include "segmentation/TouchingBones.h"
#include "segmentation/WorkingGrid.h"

namespace osteon::segmentation {
namespace {

constexpr size_t kMaxBones = 255;  // label values of a uint8 label image

class StageClock {
 public:
  explicit StageClock(std::vector<StageTiming>& timings) : timings_(timings) {}
  void finish(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    timings_.push_back({stage, std::chrono::duration<double>(now - start_).count()});
    start_ = now;
  }

 private:
  std::vector<StageTiming>& timings_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct BoneInput {
  std::string name;
  std::optional<Rgb> color;
  std::vector<int64_t> seeds;  // voxel offsets
};

// Each bone's seed voxels by its region id (bone n is id n + 1).
std::vector<std::vector<int64_t>> seedsById(const std::vector<BoneInput>& bones) {
  std::vector<std::vector<int64_t>> seeds(bones.size() + 1);
  for (size_t b = 0; b < bones.size(); ++b) seeds[b + 1] = bones[b].seeds;
  return seeds;
}

std::string formatMm(double mm) {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed << mm << " mm";
  return out.str();
}

SeedPlacementOptions seedPlacementOptions(const SegmentationParams& params) {
  SeedPlacementOptions o;
  o.snap_mm = params.seed_snap_mm;
  o.enclosure_mm = params.seed_enclosure_mm;
  o.min_area_mm2 = params.seed_min_area_mm2;
  o.rays = params.seed_rays;
  o.rays_may_miss = params.seed_rays_may_miss;
  return o;
}

std::string describeRefusal(const SeedRefusal& refusal, const SegmentationParams& params,
                            const SeedPlacementOptions& placement) {
  std::string text = std::to_string(refusal.hu) + " HU there after smoothing, ";
  const std::string range = std::to_string(params.bone_hu.lower) + ".." + std::to_string(params.bone_hu.upper) + " HU";
  if (refusal.nearest_bone_mm)
    text += "the nearest bone (" + range + ") " + formatMm(*refusal.nearest_bone_mm) + " away";
  else
    text += "no bone (" + range + ") within " + formatNumber(placement.enclosure_mm) + " mm";
  return text + ", and no cortex around it (" + std::to_string(refusal.rays_hit) + " of " +
         std::to_string(placement.rays) + " rays met bone)";
}

std::string formatPoint(const Vec3& p) {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed << "(" << p[0] << ", " << p[1] << ", " << p[2] << ") mm";
  return out.str();
}

// With `inside_body` false, growth ignores the body mask: a user's seed outside
// it (a limb the mask missed) is grown rather than dropped. At the scan's own
// thresholds growth also stays near the scan's bright bone; that mask is kept in
// `near_bright`, which must outlive the domain.
GrowthDomain boneDomain(const PreparedCt& ct, const SegmentationParams& params, bool inside_body, bool scan_thresholds,
                        Volume<uint8_t>& near_bright) {
  GrowthDomain d;
  d.hu = &ct.smoothed;
  d.allowed = ct.body && inside_body ? &*ct.body : nullptr;
  if (scan_thresholds && ct.thresholds && params.scan_bone_reach_mm > 0) {
    near_bright = nearBrightBone(ct.smoothed, ct.thresholds->bright_bone_hu, params.scan_bone_reach_mm, d.allowed);
    d.allowed = &near_bright;
  }
  d.range = params.bone_hu;
  d.window = params.propagation_window;
  return d;
}

// Union-find over region ids, to gather bones whose seeds reached one region.
class BoneGroups {
 public:
  explicit BoneGroups(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), size_t{0}); }
  size_t find(size_t a) { return parent_[a] == a ? a : parent_[a] = find(parent_[a]); }
  void join(size_t a, size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<size_t> parent_;
};

std::vector<BoneSummary> summarize(const LabelledVolume& labels) {
  const LabelImage& image = labels.image;
  const VolumeGeometry& g = image.geometry;
  struct Extent {
    int64_t voxels = 0;
    Index3 lo{INT64_MAX, INT64_MAX, INT64_MAX}, hi{-1, -1, -1};
    std::vector<bool> slices;
  };
  std::vector<Extent> extents(256);
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const uint8_t l = image.voxels[static_cast<size_t>(g.offset(x, y, z))];
        if (l == 0) continue;
        Extent& e = extents[l];
        if (e.slices.empty()) e.slices.assign(static_cast<size_t>(g.size[2]), false);
        ++e.voxels;
        const Index3 v{x, y, z};
        for (int a = 0; a < 3; ++a) e.lo[a] = std::min(e.lo[a], v[a]), e.hi[a] = std::max(e.hi[a], v[a]);
        e.slices[static_cast<size_t>(z)] = true;
      }
  std::vector<BoneSummary> bones;
  for (const LabelInfo& info : labels.table.labels) {
    const Extent& e = extents[info.value];
    BoneSummary s;
    s.label = info.value;
    s.name = info.name;
    s.voxels = e.voxels;
    s.volume_ml = static_cast<double>(e.voxels) * g.voxelVolumeMm3() / 1000.0;
    if (e.voxels > 0) {
      s.min_lps_mm = {1e300, 1e300, 1e300};
      s.max_lps_mm = {-1e300, -1e300, -1e300};
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 index{static_cast<double>(corner & 1 ? e.hi[0] : e.lo[0]),
                         static_cast<double>(corner & 2 ? e.hi[1] : e.lo[1]),
                         static_cast<double>(corner & 4 ? e.hi[2] : e.lo[2])};
        const Vec3 p = g.indexToLps(index);
        for (int a = 0; a < 3; ++a)
          s.min_lps_mm[a] = std::min(s.min_lps_mm[a], p[a]), s.max_lps_mm[a] = std::max(s.max_lps_mm[a], p[a]);
      }
      s.first_slice = e.lo[2];
      s.last_slice = e.hi[2];
      s.slices = std::count(e.slices.begin(), e.slices.end(), true);
    }
    bones.push_back(s);
  }
  return bones;
}

// Labels, names, colours, summaries and flags of bones given as region ids (bone
// n is id n + 1). With `rank_by_volume` the labels are renumbered by decreasing
// volume and named bone-1, bone-2, …; then bones under the smallest bone volume are dropped.
// "Bones that touch" as the parameters set it, on grid `g`.
SplitOptions splitOptions(const SegmentationParams& params, const VolumeGeometry& g) {
  SplitOptions split;
  split.valley_radius_mm = params.split_valley_radius_mm;
  split.barrier_factor = params.split_barrier_factor;
  split.core_depth_mm = params.touching_core_depth_mm;
  split.min_core_voxels = params.auto_min_bone_volume_ml * 1000.0 / g.voxelVolumeMm3();
  return split;
}

// The bone edges' fit (DimBoneEdges.h) as the parameters set it.
DimEdgeOptions edgeOptions(const SegmentationParams& params, double soft_tissue_hu, double bone_level_hu) {
  DimEdgeOptions edge{soft_tissue_hu, bone_level_hu, params.dim_edge_reach_mm};
  edge.trim_depth_mm = params.edge_trim_depth_mm;
  return edge;
}

SegmentationResult finishLabels(const PreparedCt& ct, const RegionVolume& filled, const std::vector<BoneInput>& bones,
                                const SegmentationParams& params, bool rank_by_volume, SegmentationResult result) {
  StageClock clock(result.timings);
  const VolumeGeometry& g = ct.smoothed.geometry;

  std::vector<int64_t> counts(bones.size() + 1, 0);
  for (RegionId id : filled.voxels) ++counts[id];
  std::vector<size_t> order;
  // --auto: a candidate that lost its voxels to its neighbours in the split is no bone.
  const double min_voxels = params.auto_min_bone_volume_ml * 1000.0 / g.voxelVolumeMm3();
  int64_t lost = 0;
  for (size_t b = 0; b < bones.size(); ++b) {
    if (rank_by_volume && static_cast<double>(counts[b + 1]) < min_voxels) {
      lost += counts[b + 1] > 0 || !bones[b].seeds.empty();
      continue;
    }
    order.push_back(b);
  }
  if (lost > 0)
    result.warnings.push_back("automatic seeds: dropped " + std::to_string(lost) + " candidate bone(s) left under " +
                              formatNumber(params.auto_min_bone_volume_ml) + " mL once touching bones were split");
  if (rank_by_volume)
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return counts[a + 1] > counts[b + 1]; });
  if (order.size() > kMaxBones) {
    result.warnings.push_back("found " + std::to_string(order.size()) + " bones; kept the " +
                              std::to_string(kMaxBones) + " largest, a label volume holds no more");
    order.resize(kMaxBones);
  }
  std::vector<uint8_t> value_of(bones.size() + 1, 0);
  LabelledVolume& labels = result.labels;
  for (size_t n = 0; n < order.size(); ++n) {
    const BoneInput& bone = bones[order[n]];
    LabelInfo info;
    info.value = static_cast<uint8_t>(n + 1);
    info.name = rank_by_volume ? "bone-" + std::to_string(n + 1) : bone.name;
    info.color = bone.color ? *bone.color : defaultLabelColor(n);
    labels.table.labels.push_back(info);
    value_of[order[n] + 1] = info.value;
  }
  labels.image = LabelImage(g);
  for (size_t v = 0; v < filled.voxels.size(); ++v) labels.image.voxels[v] = value_of[filled.voxels[v]];
  result.bones = summarize(labels);
  const std::vector<BoneChecks> checks = checkBones(labels.image, ct.smoothed, params.check_limits);
  result.bone_hu = params.bone_hu;
  result.cortical_hu = params.cortical_hu;
  const std::string thresholds = std::to_string(params.bone_hu.lower) + ".." + std::to_string(params.bone_hu.upper) +
                                 " HU" + (result.thresholds_from_scan ? " (from the scan)" : " (fixed)");
  for (size_t n = 0; n < order.size(); ++n) {
    BoneSummary& bone = result.bones[n];
    bone.seeds = static_cast<int64_t>(bones[order[n]].seeds.size());
    if (bone.voxels == 0) result.warnings.push_back("bone '" + bone.name + "': nothing grew from its seeds");
    bone.flags = checks[bone.label].flags(labels.table);
    LabelTags& tags = labels.table.tags[bone.label];
    tags.emplace_back("Osteon.Thresholds", thresholds);
    tags.emplace_back("Osteon.Flags", bone.flags.empty() ? "none" : join(bone.flags, ","));
  }
  clock.finish("labels and summary");
  return result;
}

// Growth (in `domain`), splitting, filling and clean-up for bones given as seed
// voxels; bone n grows as region id n + 1. With `rank_by_volume` the labels are
// renumbered by decreasing volume and named bone-1, bone-2, …; empty bones are dropped.
SegmentationResult labelBones(const PreparedCt& ct, const GrowthDomain& domain, const std::vector<BoneInput>& bones,
                              const SegmentationParams& params, const ProgressFn& progress, bool rank_by_volume,
                              SegmentationResult result) {
  StageClock clock(result.timings);
  const VolumeGeometry& g = ct.smoothed.geometry;

  RegionVolume claim(g);
  BoneGroups groups(bones.size() + 1);
  for (size_t b = 0; b < bones.size(); ++b) {
    const RegionId id = static_cast<RegionId>(b + 1);
    const PropagationResult grown = propagateSeeds(domain, claim, bones[b].seeds, id);
    for (RegionId other : grown.seeds_met) groups.join(id, other);
    report(progress, "growing", static_cast<double>(b + 1) / static_cast<double>(bones.size()));
  }
  clock.finish("region growing and propagation");

  std::vector<std::vector<BoneMarkers>> touching(bones.size() + 1);
  for (size_t b = 0; b < bones.size(); ++b)
    touching[groups.find(b + 1)].push_back({static_cast<RegionId>(b + 1), bones[b].seeds});
  for (const std::vector<BoneMarkers>& group : touching) {
    if (group.size() < 2) continue;
    ++result.touching_groups;
    const SplitOptions split = splitOptions(params, g);
    result.voxels_reassigned += splitTouchingBones(domain, claim, group, split);
  }
  report(progress, "splitting", 1.0);
  clock.finish("splitting touching bones");

  // Halfway between soft tissue and the scan's own bone threshold (else muscle's
  // typical 40 HU and the threshold in use): trabecular bone lies above, the
  // canal's cord and fluid below, whatever the fixed threshold.
  const double soft_tissue = ct.thresholds ? ct.thresholds->soft_tissue_hu : 40.0;
  const double bone_level = ct.thresholds ? ct.thresholds->bone_lower_hu : params.bone_hu.lower;
  const double trabecular_floor = 0.5 * (soft_tissue + bone_level);
  // The dim edge stops at the scan's own bone level: whatever the threshold in
  // use, what the scan's histogram calls soft tissue (costal cartilage at 3 mm,
  // organs with contrast) does not join a bone through it. Then the other side of
  // the same half-maximum edge: the partial-volume layer a threshold below it keeps.
  if (params.dim_edge_reach_mm > 0) {
    const EdgeFit fit = fitBoneEdges(domain, claim, edgeOptions(params, soft_tissue, bone_level));
    result.dim_edge_voxels = fit.added;
    result.trimmed_edge_voxels = fit.trimmed;
    report(progress, "dim edges", 1.0);
    clock.finish("bone edges at half-maximum");
  }

  FillOptions fill;
  fill.method = params.contour_method;
  fill.level = static_cast<float>(params.bone_hu.lower);
  fill.close_gaps_px =
      static_cast<int>(std::lround(params.fill_close_gaps_mm / std::min(g.spacing_mm[0], g.spacing_mm[1])));
  fill.min_hole_hu = static_cast<float>(trabecular_floor);
  fill.min_crease_hu = static_cast<float>(bone_level);
  RegionVolume filled = fillExternalContours(claim, ct.smoothed, fill, progress);
  if (params.fill_close_gaps_mm > 0) fillAcrossOtherAxes(filled, ct.smoothed, fill.min_hole_hu);
  claim = RegionVolume();
  clock.finish("contours and filling");

  // The user's seeds each keep their piece; the search's many seeds do not (--auto: one piece per bone).
  keepLargestPieceAndFillCavities(filled, rank_by_volume ? std::vector<std::vector<int64_t>>{} : seedsById(bones));
  report(progress, "clean-up", 1.0);
  clock.finish("one piece per bone");
  return finishLabels(ct, filled, bones, params, rank_by_volume, std::move(result));
}

}  // namespace

SegmentationParams withScanThresholds(const PreparedCt& ct, const SegmentationParams& params) {
  SegmentationParams p = params;
  if (ct.thresholds) {
    p.bone_hu.lower = ct.thresholds->bone_lower_hu;
    p.cortical_hu.lower = ct.thresholds->cortical_lower_hu;
  }
  return p;
}

Expected<PreparedCt> prepareCt(const CtVolume& ct, const SegmentationParams& params, const ProgressFn& progress) {
  if (Status s = validate(params); !s) return s.error();
  if (ct.geometry.voxelCount() == 0) return badInput("the CT volume is empty");
  PreparedCt prepared;
  StageClock clock(prepared.timings);
  auto smoothed = smoothCt(ct, params.smoothing, progress);
  if (!smoothed) return smoothed.error();
  prepared.smoothed = std::move(*smoothed);
  clock.finish("smoothing");
  if (params.restrict_to_body) {
    prepared.body = bodyMask(prepared.smoothed, bodyMaskOptions(params), progress);
    clock.finish("body mask");
  }
  if (params.thresholds != ThresholdMode::Fixed) {
    prepared.thresholds = estimateThresholds(prepared.smoothed, prepared.body ? &*prepared.body : nullptr);
    clock.finish("thresholds from the scan");
  }
  return prepared;
}

std::vector<CandidateSeed> findAllSeeds(const PreparedCt& ct, const SegmentationParams& params,
                                        Volume<uint8_t>* kept_regions, const ProgressFn& progress) {
  const VolumeGeometry& g = ct.smoothed.geometry;
  const int64_t slice_pixels = g.size[0] * g.size[1];
  if (kept_regions) *kept_regions = Volume<uint8_t>(g, 0);
  std::vector<std::vector<CandidateSeed>> per_slice(static_cast<size_t>(g.size[2]));
  std::atomic<int64_t> done{0};
  std::mutex progress_mutex;
  parallelFor(0, g.size[2], [&](int64_t k) {
    per_slice[static_cast<size_t>(k)] =
        findSeedsInSlice(ct.smoothed, ct.body ? &*ct.body : nullptr, k, params,
                         kept_regions ? kept_regions->voxels.data() + k * slice_pixels : nullptr);
    const int64_t finished = ++done;
    if (finished % 8 == 0 || finished == g.size[2]) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      report(progress, "seed search", static_cast<double>(finished) / static_cast<double>(g.size[2]));
    }
  });
  std::vector<CandidateSeed> all;
  for (std::vector<CandidateSeed>& s : per_slice) all.insert(all.end(), s.begin(), s.end());
  return all;
}

namespace {

// Where each bone's growth starts (SeedPlacement.h), or the error for the first
// bone none of whose seeds is in or on bone. Notes and warnings go to `result`.
Expected<std::vector<BoneInput>> placeBoneSeeds(const PreparedCt& ct, const GrowthDomain& domain,
                                                const std::vector<BoneSeeds>& bones, const SegmentationParams& params,
                                                SegmentationResult& result) {
  const VolumeGeometry& g = ct.smoothed.geometry;
  const SeedPlacementOptions placement = seedPlacementOptions(params);
  std::vector<std::vector<PlacedSeed>> placements(bones.size());
  for (size_t b = 0; b < bones.size(); ++b) {
    const BoneSeeds& bone = bones[b];
    std::string refusal_text;  // why the last refused seed was refused
    for (const Vec3& p : bone.points_lps_mm) {
      const Index3 voxel = nearestVoxel(g, p);
      const int64_t v = g.offset(voxel[0], voxel[1], voxel[2]);
      SeedRefusal refusal;
      const std::optional<PlacedSeed> placed = placeSeed(domain, v, placement, &refusal);
      if (!placed) {
        refusal_text = describeRefusal(refusal, params, placement);
        result.warnings.push_back("bone '" + bone.name + "': seed at " + formatPoint(p) + " ignored: " + refusal_text);
        continue;
      }
      if (placed->how == PlacedSeed::How::InsideCortex)
        result.notes.push_back("bone '" + bone.name + "': seed at " + formatPoint(p) + " lies inside the bone (" +
                               std::to_string(ct.smoothed.voxels[static_cast<size_t>(v)]) + " HU); grown from " +
                               std::to_string(placed->voxels.size()) + " points of its cortex, the nearest " +
                               formatMm(placed->moved_mm) + " away at " + formatPoint(placed->moved_to_lps_mm));
      placements[b].push_back(*placed);
    }
    if (placements[b].empty()) {
      if (bone.points_lps_mm.size() == 1)
        return badInput("bone '" + bone.name + "': its seed at " + formatPoint(bone.points_lps_mm.front()) +
                        " is not in or on a bone: " + refusal_text);
      return badInput("bone '" + bone.name + "': none of its " + std::to_string(bone.points_lps_mm.size()) +
                      " seeds is in or on a bone; the last: " + refusal_text);
    }
  }
  const std::vector<int64_t> dropped = dropEscapedRayHits(domain, placements);
  std::vector<BoneInput> inputs;
  for (size_t b = 0; b < bones.size(); ++b) {
    if (dropped[b] > 0)
      result.notes.push_back("bone '" + bones[b].name + "': " + std::to_string(dropped[b]) +
                             " of its cortex points lay on bone that holds more of another bone's seeds (rays "
                             "through a thin cortex) and were dropped");
    BoneInput input{bones[b].name, bones[b].color, {}};
    for (const PlacedSeed& placed : placements[b])
      input.seeds.insert(input.seeds.end(), placed.voxels.begin(), placed.voxels.end());
    inputs.push_back(std::move(input));
  }
  return inputs;
}

// The thresholds a run starts with: the scan's own with Scan, else the fixed
// ones. Says in `result` which.
SegmentationParams startingThresholds(const PreparedCt& ct, const SegmentationParams& given,
                                      SegmentationResult& result) {
  result.thresholds_from_scan = given.thresholds == ThresholdMode::Scan && ct.thresholds;
  return result.thresholds_from_scan ? withScanThresholds(ct, given) : given;
}

std::string describeThresholds(const SegmentationParams& params) {
  return "bone from " + std::to_string(params.bone_hu.lower) + " HU, cortical seeds from " +
         std::to_string(params.cortical_hu.lower) + " HU";
}

// A bone left with under `fraction` of what its seeds' structures hold (shared
// equally between the bones whose seeds lie in them) lost most of its bone to a
// neighbour, or its seed lay on a sliver: said by name, so it is never silent.
void warnOfSmallBones(const BoneStructures& structures, const std::vector<std::vector<size_t>>& owners,
                      const RegionVolume& claim, const std::vector<BoneInput>& inputs, double fraction,
                      SegmentationResult& result) {
  if (fraction <= 0) return;
  std::vector<int64_t> structure_voxels(owners.size(), 0);
  for (uint32_t s : structures.ids.voxels) ++structure_voxels[s];
  std::vector<double> expected(inputs.size(), 0.0);
  for (size_t s = 1; s < owners.size(); ++s)
    for (size_t b : owners[s]) expected[b] += static_cast<double>(structure_voxels[s]) / owners[s].size();
  std::vector<int64_t> kept(inputs.size(), 0);
  for (RegionId id : claim.voxels)
    if (id != 0 && id <= inputs.size()) ++kept[id - 1];
  for (size_t b = 0; b < inputs.size(); ++b)
    if (!inputs[b].seeds.empty() && kept[b] < fraction * expected[b])
      result.warnings.push_back("bone '" + inputs[b].name + "' is small: " + std::to_string(kept[b]) +
                                " voxels, under " + formatNumber(100 * fraction) + " % of the " +
                                std::to_string(std::lround(expected[b])) +
                                " its seeds' bone suggests (most of it went to a neighbour, or the seed lies on a "
                                "sliver); check it");
}

// The scan's filled bone and its structures; on a coarse scan the structures come
// from a finer working grid, while the seeds, the split and the labels stay on the
// scan's own.
struct MaskAndStructures {
  FilledMask mask;
  BoneStructures structures;
};
MaskAndStructures maskAndStructures(const CtVolume& smoothed, const Volume<uint8_t>* body,
                                    const FilledMaskOptions& fill, const SegmentationParams& params,
                                    StageClock& clock) {
  const Index3 factor = workingGridFactor(smoothed.geometry, params.working_spacing_mm);
  MaskAndStructures out{filledBoneMask(smoothed, body, fill), {}};
  clock.finish("filled bone mask");
  if (factor == Index3{1, 1, 1}) {
    out.structures = boneStructures(out.mask.inside, {params.structure_merge_ratio});
  } else {
    const Volume<uint8_t> fine_body = body ? upsampledNearest(*body, factor) : Volume<uint8_t>();
    const FilledMask fine_mask = filledBoneMask(upsampled(smoothed, factor), body ? &fine_body : nullptr, fill);
    out.structures = boneStructures(fine_mask.inside, {params.structure_merge_ratio});
    out.structures.ids = coarseIdsOf(out.structures.ids, factor, out.mask.inside);
  }
  return out;
}

// Each bone's starting voxels, each click in the one structure most of its starting
// voxels lie in (a ray through a thin cortex onto the next bone is outvoted), and the
// structures each bone's clicks fell in. A bone none of whose seeds lies in or on bone
// is reported failed; none at all is an error.
Expected<std::vector<BoneInput>> seedInputs(const PreparedCt& ct, const std::vector<BoneSeeds>& bones,
                                            const MaskAndStructures& found, const GrowthDomain& domain,
                                            const SegmentationParams& params,
                                            std::vector<std::vector<uint32_t>>& structures_of,
                                            SegmentationResult& result) {
  const VolumeGeometry& g = ct.smoothed.geometry;
  const SeedPlacementOptions placement = seedPlacementOptions(params);
  const Volume<uint32_t>& ids = found.structures.ids;
  std::vector<BoneInput> inputs;
  structures_of.assign(bones.size(), {});
  std::string refusal_text;  // why the last refused seed was refused
  for (size_t b = 0; b < bones.size(); ++b) {
    BoneInput input{bones[b].name, bones[b].color, {}};
    refusal_text.clear();
    for (const Vec3& p : bones[b].points_lps_mm) {
      const Index3 voxel = nearestVoxel(g, p);
      const int64_t v = g.offset(voxel[0], voxel[1], voxel[2]);
      std::vector<int64_t> starts;
      if (found.mask.inside.voxels[static_cast<size_t>(v)]) {
        starts.push_back(v);
      } else {
        SeedRefusal refusal;
        const std::optional<PlacedSeed> placed = placeSeed(domain, v, placement, &refusal);
        if (!placed) {
          refusal_text = describeRefusal(refusal, params, placement);
          result.warnings.push_back("bone '" + bones[b].name + "': seed at " + formatPoint(p) +
                                    " ignored: " + refusal_text);
          continue;
        }
        starts = placed->voxels;
        result.notes.push_back("bone '" + bones[b].name + "': seed at " + formatPoint(p) + " lies off bone (" +
                               std::to_string(ct.smoothed.voxels[static_cast<size_t>(v)]) + " HU); it starts from " +
                               std::to_string(starts.size()) + " bone voxel(s), the nearest " +
                               formatMm(placed->moved_mm) + " away");
      }
      std::unordered_map<uint32_t, int> votes;
      for (int64_t s : starts) ++votes[ids.voxels[static_cast<size_t>(s)]];
      uint32_t best = 0;
      int most = 0;
      for (const auto& [id, n] : votes)
        if (id != 0 && (n > most || (n == most && id < best))) best = id, most = n;
      if (best == 0) continue;
      structures_of[b].push_back(best);
      for (int64_t s : starts)
        if (ids.voxels[static_cast<size_t>(s)] == best) input.seeds.push_back(s);
    }
    if (input.seeds.empty()) {
      result.failed_bones.push_back(bones[b].name);
      result.warnings.push_back("bone '" + bones[b].name + "' FAILED: none of its seeds lies in or on bone" +
                                (refusal_text.empty() ? std::string() : "; the last: " + refusal_text));
    }
    inputs.push_back(std::move(input));
  }
  if (result.failed_bones.size() == bones.size()) {
    if (bones.size() == 1 && bones.front().points_lps_mm.size() == 1)
      return badInput("bone '" + bones.front().name + "': its seed at " +
                      formatPoint(bones.front().points_lps_mm.front()) + " is not in or on a bone: " + refusal_text);
    return badInput("no bone could be grown: none of the seeds lies in or on bone (" + describeThresholds(params) +
                    ")");
  }
  return inputs;
}

// Each structure to the bone whose seeds lie in it (owners: each structure's bones);
// a structure several bones' seeds lie in is shared out between them by competitive
// growth, one structure at a time, the others keeping their bone.
RegionVolume claimStructures(const BoneStructures& structures, const std::vector<std::vector<size_t>>& owners,
                             const std::vector<BoneInput>& inputs, const GrowthDomain& domain,
                             const SplitOptions& split, SegmentationResult& result) {
  const VolumeGeometry& g = structures.ids.geometry;
  RegionVolume claim(g, 0);
  for (size_t v = 0; v < claim.voxels.size(); ++v) {
    const uint32_t s = structures.ids.voxels[v];
    if (s != 0 && !owners[s].empty()) claim.voxels[v] = static_cast<RegionId>(owners[s].front() + 1);
  }
  // The voxels of each structure that several bones' seeds lie in, gathered in one pass.
  std::vector<std::vector<int64_t>> shared_voxels(size_t{structures.count} + 1);
  for (size_t v = 0; v < claim.voxels.size(); ++v) {
    const uint32_t s = structures.ids.voxels[v];
    if (s != 0 && owners[s].size() >= 2) shared_voxels[s].push_back(static_cast<int64_t>(v));
  }
  RegionVolume shared(g, 0);
  for (uint32_t s = 1; s <= structures.count; ++s) {
    if (owners[s].size() < 2) continue;
    ++result.touching_groups;
    for (int64_t v : shared_voxels[s]) shared.voxels[static_cast<size_t>(v)] = claim.voxels[static_cast<size_t>(v)];
    std::vector<BoneMarkers> group;
    for (size_t b : owners[s]) {
      BoneMarkers markers{static_cast<RegionId>(b + 1), {}};
      for (int64_t v : inputs[b].seeds)
        if (structures.ids.voxels[static_cast<size_t>(v)] == s) markers.seeds.push_back(v);
      group.push_back(std::move(markers));
    }
    result.voxels_reassigned += splitTouchingBones(domain, shared, group, split);
    for (int64_t v : shared_voxels[s]) {
      claim.voxels[static_cast<size_t>(v)] = shared.voxels[static_cast<size_t>(v)];
      shared.voxels[static_cast<size_t>(v)] = 0;
    }
  }
  return claim;
}

// The outline at the local half-maximum of its edge (DimBoneEdges.h): a scan's own
// threshold lies below a bright cortex's half-maximum, and the partial-volume layer
// it keeps leaves. Nothing joins from another structure.
void fitEdgesOfClaimedStructures(const PreparedCt& ct, const Volume<uint8_t>* body, const BoneStructures& structures,
                                 const std::vector<std::vector<size_t>>& owners, const GrowthDomain& domain,
                                 const SegmentationParams& params, double soft_tissue, RegionVolume& claim,
                                 SegmentationResult& result) {
  const VolumeGeometry& g = ct.smoothed.geometry;
  Volume<uint8_t> edge_allowed(g, 0);
  for (size_t v = 0; v < edge_allowed.voxels.size(); ++v) {
    const uint32_t s = structures.ids.voxels[v];
    edge_allowed.voxels[v] = (!body || body->voxels[v]) && (s == 0 || !owners[s].empty());
  }
  GrowthDomain edge_domain = domain;
  edge_domain.allowed = &edge_allowed;
  const double bone_level = ct.thresholds ? ct.thresholds->bone_lower_hu : params.bone_hu.lower;
  DimEdgeOptions edge_options = edgeOptions(params, soft_tissue, bone_level);
  edge_options.keep_below_hu = params.bone_hu.lower;
  const EdgeFit edges = fitBoneEdges(edge_domain, claim, edge_options);
  result.dim_edge_voxels = edges.added;
  result.trimmed_edge_voxels = edges.trimmed;
}

// The 3D method (SegmentationMethod::Watershed): the filled bone mask
// (FilledBoneMask.h) cut at its thin contacts into structures (BoneStructures.h);
// each bone is the structures its seeds lie in, and a structure holding the seeds
// of several bones is shared out between them by competitive growth
// (TouchingBones.h). A bone none of whose seeds lies in or on bone is reported
// by name and left empty; the others are written.
Expected<SegmentationResult> segmentByStructures(const PreparedCt& ct, const std::vector<BoneSeeds>& bones,
                                                 const SegmentationParams& given, bool inside_body,
                                                 SegmentationResult result, const ProgressFn& progress) {
  StageClock clock(result.timings);
  SegmentationParams params = given;
  result.thresholds_from_scan = given.thresholds != ThresholdMode::Fixed && ct.thresholds.has_value();
  if (result.thresholds_from_scan) params = withScanThresholds(ct, given);
  const double soft_tissue = ct.thresholds ? ct.thresholds->soft_tissue_hu : 40.0;
  FilledMaskOptions fill;
  fill.threshold_hu = params.bone_hu.lower;
  fill.close_gaps_mm = params.fill_close_gaps_mm;
  fill.min_hole_hu = static_cast<int>(std::lround(0.5 * (soft_tissue + params.bone_hu.lower)));
  const Volume<uint8_t>* body = ct.body && inside_body ? &*ct.body : nullptr;
  const MaskAndStructures found = maskAndStructures(ct.smoothed, body, fill, params, clock);
  const BoneStructures& structures = found.structures;
  report(progress, "structures", 1.0);
  clock.finish("structures (distance watershed)");

  GrowthDomain domain;
  domain.hu = &ct.smoothed;
  domain.allowed = &found.mask.inside;
  domain.range = params.bone_hu;
  domain.window = params.propagation_window;
  std::vector<std::vector<uint32_t>> structures_of;
  auto inputs = seedInputs(ct, bones, found, domain, params, structures_of, result);
  if (!inputs) return inputs.error();

  // Which bones each structure holds.
  std::vector<std::vector<size_t>> owners(size_t{structures.count} + 1);
  for (size_t b = 0; b < bones.size(); ++b)
    for (uint32_t s : structures_of[b])
      if (std::find(owners[s].begin(), owners[s].end(), b) == owners[s].end()) owners[s].push_back(b);
  SplitOptions split = splitOptions(params, ct.smoothed.geometry);
  split.thickness_weight = params.split_thickness_weight;
  RegionVolume claim = claimStructures(structures, owners, *inputs, domain, split, result);
  report(progress, "splitting", 1.0);
  clock.finish("splitting touching bones");
  if (params.dim_edge_reach_mm > 0) {
    fitEdgesOfClaimedStructures(ct, body, structures, owners, domain, params, soft_tissue, claim, result);
    clock.finish("bone edges at half-maximum");
  }
  keepLargestPieceAndFillCavities(claim, seedsById(*inputs));
  report(progress, "clean-up", 1.0);
  clock.finish("one piece per bone");
  warnOfSmallBones(structures, owners, claim, *inputs, params.small_bone_fraction, result);
  return finishLabels(ct, claim, *inputs, params, false, std::move(result));
}
}  // namespace

Expected<SegmentationResult> segmentFromSeeds(const PreparedCt& ct, const std::vector<BoneSeeds>& lists,
                                              const SegmentationParams& given, const ProgressFn& progress) {
  if (Status s = validate(given); !s) return s.error();
  const std::vector<BoneSeeds> bones = acceptedSeeds(lists);
  if (bones.empty()) return badInput("no seeds given: name at least one bone with a seed, or use automatic seeds");
  if (bones.size() > kMaxBones)
    return badInput(std::to_string(bones.size()) + " bones given; a label volume holds at most 255");
  SegmentationResult result;
  result.timings = ct.timings;
  const VolumeGeometry& g = ct.smoothed.geometry;
  // A seed outside the body mask is the user's word that there is bone there.
  bool inside_body = true;
  for (const BoneSeeds& bone : bones)
    for (const Vec3& p : bone.points_lps_mm) {
      const Index3 voxel = nearestVoxel(g, p);
      if (!g.contains(voxel))
        return badInput("bone '" + bone.name + "': seed at " + formatPoint(p) + " lies outside the CT volume");
      if (inside_body && ct.body && ct.body->at(voxel[0], voxel[1], voxel[2]) == 0) {
        inside_body = false;
        result.warnings.push_back("bone '" + bone.name + "': seed at " + formatPoint(p) +
                                  " lies outside the body mask; bones are grown without the mask");
      }
    }
  if (given.method == SegmentationMethod::Watershed)
    return segmentByStructures(ct, bones, given, inside_body, std::move(result), progress);
  SegmentationResult attempt = result;
  SegmentationParams params = startingThresholds(ct, given, attempt);
  Volume<uint8_t> near_bright;
  GrowthDomain domain = boneDomain(ct, params, inside_body, attempt.thresholds_from_scan, near_bright);
  auto inputs = placeBoneSeeds(ct, domain, bones, params, attempt);
  if (!inputs && given.thresholds == ThresholdMode::Automatic && ct.thresholds) {
    // Dim bone (low dose, thick slices, osteoporosis): the fixed thresholds miss it.
    const std::string why = inputs.error().message;
    params = withScanThresholds(ct, given);
    attempt = result;
    attempt.thresholds_from_scan = true;
    attempt.notes.push_back("no bone at the fixed thresholds (" + why +
                            "); using the scan's own: " + ct.thresholds->describe());
    domain = boneDomain(ct, params, inside_body, true, near_bright);
    inputs = placeBoneSeeds(ct, domain, bones, params, attempt);
  }
  if (!inputs) return inputs.error();
  return labelBones(ct, domain, *inputs, params, progress, false, std::move(attempt));
}

Expected<SegmentationResult> segmentAutomatically(const PreparedCt& ct, const SegmentationParams& given,
                                                  const ProgressFn& progress) {
  if (Status s = validate(given); !s) return s.error();
  SegmentationResult result;
  result.timings = ct.timings;
  SegmentationParams params = startingThresholds(ct, given, result);
  StageClock clock(result.timings);
  auto searchAndGroup = [&](const SegmentationParams& p) {
    Volume<uint8_t> kept_regions;
    const std::vector<CandidateSeed> seeds = findAllSeeds(ct, p, &kept_regions, progress);
    result.candidate_seeds = static_cast<int64_t>(seeds.size());
    clock.finish("seed search");
    SeedGrouping grouping = groupSeedsIntoBones(ct.smoothed, seeds, kept_regions, p);
    report(progress, "grouping", 1.0);
    clock.finish("grouping seeds into bones");
    return grouping;
  };
  SeedGrouping grouping = searchAndGroup(params);
  if (grouping.bones.empty() && given.thresholds == ThresholdMode::Automatic && ct.thresholds) {
    result.notes.push_back("no bone at the fixed thresholds (" + describeThresholds(params) +
                           "); using the scan's own: " + ct.thresholds->describe());
    params = withScanThresholds(ct, given);
    result.thresholds_from_scan = true;
    grouping = searchAndGroup(params);
  }
  if (grouping.bones.empty())
    return badInput("automatic seeds: no bone found (no cortical region of " +
                    formatNumber(params.auto_min_bone_volume_ml) + " mL or more within " +
                    std::to_string(params.cortical_hu.lower) + ".." + std::to_string(params.cortical_hu.upper) +
                    " HU)");
  if (grouping.dropped > 0)
    result.warnings.push_back("automatic seeds: dropped " + std::to_string(grouping.dropped) +
                              " candidate group(s) smaller than " + formatNumber(params.auto_min_bone_volume_ml) +
                              " mL (specks, vessels with contrast)");
  result.split_groups = grouping.split;
  std::vector<BoneInput> bones;
  for (const SeedGroup& group : grouping.bones) bones.push_back({"", std::nullopt, group.markers});
  Volume<uint8_t> near_bright;
  const GrowthDomain domain = boneDomain(ct, params, true, result.thresholds_from_scan, near_bright);
  return labelBones(ct, domain, bones, params, progress, true, std::move(result));
}

}  // namespace osteon::segmentation
