#include "evaluation/Perturbations.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "common/DistanceTransform.h"

namespace osteon::evaluation {
namespace {

int16_t clampedHu(double v) { return static_cast<int16_t>(std::clamp(std::lround(v), -1024L, 3071L)); }

// A case on `geometry` whose voxels are filled by the caller; names, tables and
// seeds as in `c`.
ReferenceCase emptyLike(const ReferenceCase& c, const VolumeGeometry& geometry) {
  ReferenceCase out;
  out.name = c.name;
  out.value = c.value;
  out.is_bone = c.is_bone;
  out.interior_seeds = c.interior_seeds;
  out.ct = CtVolume(geometry, -1024);
  out.labels = Volume<int16_t>(geometry, 0);
  return out;
}

double trilinear(const CtVolume& ct, const Vec3& index) {
  const VolumeGeometry& g = ct.geometry;
  Index3 lo;
  double t[3];
  for (int a = 0; a < 3; ++a) {
    const double i = std::clamp(index[a], 0.0, static_cast<double>(g.size[a] - 1));
    lo[a] = std::min<int64_t>(static_cast<int64_t>(std::floor(i)), std::max<int64_t>(g.size[a] - 2, 0));
    t[a] = g.size[a] > 1 ? i - static_cast<double>(lo[a]) : 0.0;
  }
  double sum = 0;
  for (int corner = 0; corner < 8; ++corner) {
    double w = 1;
    Index3 at;
    for (int a = 0; a < 3; ++a) {
      const bool up = (corner >> a) & 1;
      at[a] = std::min(lo[a] + (up ? 1 : 0), g.size[a] - 1);
      w *= up ? t[a] : 1 - t[a];
    }
    if (w > 0) sum += w * ct.at(at[0], at[1], at[2]);
  }
  return sum;
}

}  // namespace

void changeIntensities(CtVolume& ct, double scale, double offset_hu, double noise_sigma_hu, unsigned noise_seed) {
  if (scale == 1 && offset_hu == 0 && noise_sigma_hu <= 0) return;  // nothing clamped that was not changed
  if (noise_sigma_hu <= 0) {
    for (int16_t& hu : ct.voxels) hu = clampedHu(hu * scale + offset_hu);
    return;
  }
  std::mt19937 random(noise_seed);
  std::normal_distribution<double> noise(0.0, noise_sigma_hu);
  for (int16_t& hu : ct.voxels) hu = clampedHu(hu * scale + offset_hu + noise(random));
}

double noiseSigmaHu(const CtVolume& ct) {
  std::vector<int> differences;
  const VolumeGeometry& g = ct.geometry;
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x + 1 < g.size[0]; ++x) {
        const int a = ct.at(x, y, z), b = ct.at(x + 1, y, z);
        if (std::abs(a) <= 100 && std::abs(b) <= 100) differences.push_back(a - b);
      }
  if (differences.empty()) return 0;
  auto middle = differences.begin() + static_cast<std::ptrdiff_t>(differences.size() / 2);
  std::nth_element(differences.begin(), middle, differences.end());
  const int median = *middle;
  for (int& d : differences) d = std::abs(d - median);
  std::nth_element(differences.begin(), middle, differences.end());
  return *middle / 0.6745 / std::sqrt(2.0);
}

ReferenceCase withSeedsMoved(const ReferenceCase& c, double min_depth_mm, double min_move_mm, unsigned seed) {
  ReferenceCase out = c;
  std::mt19937 random(seed);
  const VolumeGeometry& g = c.labels.geometry;
  for (BoneSeeds& bone : out.interior_seeds) {
    const auto value = c.value.find(bone.name);
    if (value == c.value.end() || bone.points_lps_mm.empty()) continue;
    Volume<uint8_t> inside(g, 0);
    for (size_t v = 0; v < inside.voxels.size(); ++v) inside.voxels[v] = c.labels.voxels[v] == value->second;
    const std::vector<float> depth2 = squaredDistanceToOutside(inside);
    const float deepest = *std::max_element(depth2.begin(), depth2.end());
    const float wanted = std::min(static_cast<float>(min_depth_mm * min_depth_mm), deepest);
    const Vec3 first = bone.points_lps_mm.front();
    std::vector<int64_t> deep, deep_and_away;
    for (size_t v = 0; v < depth2.size(); ++v) {
      if (depth2[v] < wanted || depth2[v] == 0) continue;
      deep.push_back(static_cast<int64_t>(v));
      const Index3 i = g.indexOf(static_cast<int64_t>(v));
      const Vec3 p = g.indexToLps({double(i[0]), double(i[1]), double(i[2])});
      if (norm(p - first) >= min_move_mm) deep_and_away.push_back(static_cast<int64_t>(v));
    }
    const std::vector<int64_t>& pool = deep_and_away.empty() ? deep : deep_and_away;
    if (pool.empty()) continue;
    const int64_t v = pool[std::uniform_int_distribution<size_t>(0, pool.size() - 1)(random)];
    const Index3 i = g.indexOf(v);
    bone.points_lps_mm = {g.indexToLps({double(i[0]), double(i[1]), double(i[2])})};
    bone.states.clear();
  }
  return out;
}

ReferenceCase resampledAroundBones(const ReferenceCase& c, double spacing_mm, double margin_mm) {
  const VolumeGeometry& g = c.ct.geometry;
  IndexBox box;
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const auto bone = c.is_bone.find(c.labels.at(x, y, z));
        if (bone != c.is_bone.end() && bone->second) box.include({x, y, z});
      }
  if (box.empty()) box = IndexBox{{0, 0, 0}, {g.size[0] - 1, g.size[1] - 1, g.size[2] - 1}};
  Index3 margin;
  for (int a = 0; a < 3; ++a) margin[a] = static_cast<int64_t>(std::ceil(margin_mm / g.spacing_mm[a]));
  box = box.grownBy(margin).clippedTo(g);
  // The new grid covers the same extent, from the box's first voxel centre (its
  // last voxel centre at or just beyond the box's, where the CT is clamped).
  VolumeGeometry fine = g;
  fine.origin_lps_mm = g.indexToLps({double(box.lo[0]), double(box.lo[1]), double(box.lo[2])});
  for (int a = 0; a < 3; ++a) {
    const double extent = static_cast<double>(box.hi[a] - box.lo[a]) * g.spacing_mm[a];
    fine.spacing_mm[a] = spacing_mm;
    fine.size[a] = static_cast<int64_t>(std::ceil(extent / spacing_mm - 1e-9)) + 1;
  }
  ReferenceCase out = emptyLike(c, fine);
  for (int64_t z = 0; z < fine.size[2]; ++z)
    for (int64_t y = 0; y < fine.size[1]; ++y)
      for (int64_t x = 0; x < fine.size[0]; ++x) {
        const Vec3 at = g.lpsToIndex(fine.indexToLps({double(x), double(y), double(z)}));
        out.ct.at(x, y, z) = clampedHu(trilinear(c.ct, at));
        Index3 nearest;
        for (int a = 0; a < 3; ++a) nearest[a] = std::clamp<int64_t>(std::lround(at[a]), 0, g.size[a] - 1);
        out.labels.at(x, y, z) = c.labels.at(nearest[0], nearest[1], nearest[2]);
      }
  return out;
}

ReferenceCase croppedToHalf(const ReferenceCase& c, int axis, bool upper) {
  const VolumeGeometry& g = c.ct.geometry;
  const int64_t half = g.size[axis] / 2;
  Index3 lo{0, 0, 0};
  VolumeGeometry part = g;
  if (upper) lo[axis] = half;
  part.size[axis] = upper ? g.size[axis] - half : half;
  part.origin_lps_mm = g.indexToLps({double(lo[0]), double(lo[1]), double(lo[2])});
  ReferenceCase out = emptyLike(c, part);
  for (int64_t z = 0; z < part.size[2]; ++z)
    for (int64_t y = 0; y < part.size[1]; ++y)
      for (int64_t x = 0; x < part.size[0]; ++x) {
        out.ct.at(x, y, z) = c.ct.at(x + lo[0], y + lo[1], z + lo[2]);
        out.labels.at(x, y, z) = c.labels.at(x + lo[0], y + lo[1], z + lo[2]);
      }
  out.interior_seeds.clear();
  for (BoneSeeds bone : c.interior_seeds) {
    std::vector<Vec3> kept;
    for (const Vec3& p : bone.points_lps_mm) {
      const Vec3 i = part.lpsToIndex(p);
      if (part.contains({std::lround(i[0]), std::lround(i[1]), std::lround(i[2])})) kept.push_back(p);
    }
    if (kept.empty()) continue;
    bone.points_lps_mm = kept;
    bone.states.clear();
    out.interior_seeds.push_back(std::move(bone));
  }
  return out;
}

}  // namespace osteon::evaluation
