#include "segmentation/SeedPlacement.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>

namespace osteon::segmentation {
namespace {

constexpr double kPi = 3.14159265358979323846;

double distanceMm(const VolumeGeometry& g, const Index3& a, const Index3& b) {
  double sum = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = static_cast<double>(a[axis] - b[axis]) * g.spacing_mm[axis];
    sum += d * d;
  }
  return std::sqrt(sum);
}

// Bone in the slices near a seed, as regions: a voxel counts as bone only when its
// 8-connected region in its slice covers min_area_mm2, so that noise above the
// threshold inside trabecular bone or marrow is neither a seed nor a cortex.
// Regions are grown on first use.
class BoneRegions {
 public:
  BoneRegions(const GrowthDomain& domain, double min_area_mm2) : domain_(domain) {
    const VolumeGeometry& g = domain.hu->geometry;
    min_pixels_ = static_cast<size_t>(std::ceil(min_area_mm2 / (g.spacing_mm[0] * g.spacing_mm[1])));
  }

  bool isBone(int64_t voxel) {
    if (!domain_.qualifies(voxel)) return false;
    const VolumeGeometry& g = domain_.hu->geometry;
    const int64_t pixels = g.size[0] * g.size[1], k = voxel / pixels;
    Slice& slice = slices_[k];
    if (slice.claim.empty()) slice.claim.assign(static_cast<size_t>(pixels), 0);
    const size_t p = static_cast<size_t>(voxel % pixels);
    if (slice.claim[p] == 0) {
      if (slice.areas.size() + 1 >= std::numeric_limits<RegionId>::max()) return true;  // never in practice
      const RegionId id = static_cast<RegionId>(slice.areas.size() + 1);
      slice.areas.push_back(
          growRegionInSlice(domain_.slice(k), slice.claim.data(), static_cast<int32_t>(p), domain_.range, id).size());
    }
    return slice.areas[slice.claim[p] - 1] >= min_pixels_;
  }

 private:
  struct Slice {
    std::vector<RegionId> claim;
    std::vector<size_t> areas;  // by region id − 1
  };
  const GrowthDomain& domain_;
  size_t min_pixels_ = 1;
  std::map<int64_t, Slice> slices_;
};

// Calls visit(voxel, distance in mm) for every voxel within radius_mm of centre.
template <class Visit>
void forEachVoxelWithin(const VolumeGeometry& g, const Index3& centre, double radius_mm, Visit&& visit) {
  Index3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    const auto reach = static_cast<int64_t>(std::floor(radius_mm / g.spacing_mm[a]));
    lo[a] = std::max<int64_t>(0, centre[a] - reach);
    hi[a] = std::min(g.size[a] - 1, centre[a] + reach);
  }
  for (int64_t z = lo[2]; z <= hi[2]; ++z)
    for (int64_t y = lo[1]; y <= hi[1]; ++y)
      for (int64_t x = lo[0]; x <= hi[0]; ++x)
        if (const double d = distanceMm(g, {x, y, z}, centre); d <= radius_mm) visit(g.offset(x, y, z), d);
}

// The brightest bone voxel within `radius_mm` of `centre`.
std::optional<int64_t> brightestBoneNear(const GrowthDomain& domain, BoneRegions& bone, const Index3& centre,
                                         double radius_mm) {
  std::optional<int64_t> best;
  int best_hu = 0;
  forEachVoxelWithin(domain.hu->geometry, centre, radius_mm, [&](int64_t v, double) {
    const int hu = domain.hu->voxels[static_cast<size_t>(v)];
    if ((!best || hu > best_hu) && bone.isBone(v)) best = v, best_hu = hu;
  });
  return best;
}

// The first bone voxel along each of `rays` directions in slice k from (x, y),
// within reach_mm; rays that find none are left out.
std::vector<int64_t> castRaysInSlice(const GrowthDomain& domain, BoneRegions& bone, double x, double y, int64_t k,
                                     int rays, double reach_mm) {
  const VolumeGeometry& g = domain.hu->geometry;
  const double step_mm = 0.5 * std::min(g.spacing_mm[0], g.spacing_mm[1]);
  std::vector<int64_t> hits;
  for (int r = 0; r < rays; ++r) {
    const double angle = 2 * kPi * r / rays;
    const double dx = std::cos(angle) * step_mm / g.spacing_mm[0], dy = std::sin(angle) * step_mm / g.spacing_mm[1];
    for (double t = 0; t <= reach_mm; t += step_mm) {
      const double s = t / step_mm;
      const Index3 p{std::llround(x + s * dx), std::llround(y + s * dy), k};
      if (!g.contains(p)) break;
      const int64_t v = g.offset(p[0], p[1], p[2]);
      if (bone.isBone(v)) {
        hits.push_back(v);
        break;
      }
    }
  }
  return hits;
}

std::optional<double> nearestBoneMm(BoneRegions& bone, const VolumeGeometry& g, const Index3& centre,
                                    double radius_mm) {
  std::optional<double> best;
  forEachVoxelWithin(g, centre, radius_mm, [&](int64_t v, double d) {
    if ((!best || d < *best) && bone.isBone(v)) best = d;
  });
  return best;
}

PlacedSeed placedAt(const VolumeGeometry& g, PlacedSeed::How how, std::vector<int64_t> voxels, const Index3& seed) {
  PlacedSeed placed;
  placed.how = how;
  placed.voxels = std::move(voxels);
  placed.moved_mm = std::numeric_limits<double>::max();
  for (int64_t v : placed.voxels) {
    const Index3 at = g.indexOf(v);
    const double d = distanceMm(g, at, seed);
    if (d < placed.moved_mm) {
      placed.moved_mm = d;
      placed.moved_to_lps_mm = g.indexToLps({double(at[0]), double(at[1]), double(at[2])});
    }
  }
  return placed;
}

}  // namespace

std::optional<PlacedSeed> placeSeed(const GrowthDomain& domain, int64_t seed, const SeedPlacementOptions& options,
                                    SeedRefusal* refusal) {
  assert(options.snap_mm >= 0 && options.enclosure_mm >= 0 && options.min_area_mm2 >= 0);
  assert(options.rays_may_miss >= 0 && options.rays_may_miss < options.rays);
  const VolumeGeometry& g = domain.hu->geometry;
  const Index3 at = g.indexOf(seed);
  BoneRegions bone(domain, options.min_area_mm2);
  if (bone.isBone(seed)) return placedAt(g, PlacedSeed::How::OnBone, {seed}, at);
  if (auto snapped = brightestBoneNear(domain, bone, at, options.snap_mm))
    return placedAt(g, PlacedSeed::How::Snapped, {*snapped}, at);

  const int needed = options.rays - options.rays_may_miss;
  int best_hits = 0;
  for (int64_t dk : {0, -1, 1}) {
    const int64_t k = at[2] + dk;
    if (k < 0 || k >= g.size[2]) continue;
    std::vector<int64_t> hits = castRaysInSlice(domain, bone, static_cast<double>(at[0]), static_cast<double>(at[1]), k,
                                                options.rays, options.enclosure_mm);
    best_hits = std::max(best_hits, static_cast<int>(hits.size()));
    if (static_cast<int>(hits.size()) >= needed) return placedAt(g, PlacedSeed::How::InsideCortex, std::move(hits), at);
  }
  if (refusal) {
    refusal->hu = domain.hu->voxels[static_cast<size_t>(seed)];
    refusal->nearest_bone_mm = nearestBoneMm(bone, g, at, options.enclosure_mm);
    refusal->rays_hit = best_hits;
  }
  return std::nullopt;
}

}  // namespace osteon::segmentation
