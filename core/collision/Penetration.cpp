#include "collision/Penetration.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osteon::collision {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Box {
  Vec3 low{kInfinity, kInfinity, kInfinity}, high{-kInfinity, -kInfinity, -kInfinity};

  void add(const Vec3& p) {
    for (int d = 0; d < 3; ++d) {
      low[d] = std::min(low[d], p[d]);
      high[d] = std::max(high[d], p[d]);
    }
  }
  void add(const Box& other) {
    if (!other.empty()) add(other.low), add(other.high);
  }
  bool empty() const { return low[0] > high[0]; }
};

// One surface's part inside the other bone.
struct SurfaceInside {
  double least_distance = kInfinity;  // the field's value at the deepest sample (negative inside)
  Vec3 deepest_lps_mm{0, 0, 0};
  Box in_own_frame, in_other_frame;  // of the samples inside: in x's frame, in y's
};

// Walks x's surface, from the `seeds` triangles (or every triangle when `every`)
// over the triangles with a sample inside y, sampling each at most y's field
// spacing apart (its corners once, however many triangles share them).
SurfaceInside walkInside(const SolidBone& x, const Pose& pose_x, const SolidBone& y, const Pose& pose_y,
                         const std::vector<uint32_t>& seeds, bool every) {
  const SignedDistanceField& field = y.distanceField();
  const double h = field.spacingMm();
  const Mat3 rotation = transposed(pose_y.rotation) * pose_x.rotation;  // x's frame → y's
  const Vec3 shift = transposed(pose_y.rotation) * (pose_x.translation_mm - pose_y.translation_mm);
  const size_t count = x.triangles().size();
  std::vector<uint8_t> queued(count, 0);
  std::vector<uint32_t> queue;
  if (every) {
    queue.resize(count);
    for (uint32_t t = 0; t < count; ++t) queue[t] = t;
  } else {
    for (uint32_t t : seeds)
      if (t < count && !queued[t]) queued[t] = 1, queue.push_back(t);
  }
  const size_t seed_count = queue.size();
  SurfaceInside found;
  const Mat3 back = transposed(rotation);
  auto keep = [&](const Vec3& p, double s) {  // p in y's frame, s < 0
    found.in_other_frame.add(p);
    found.in_own_frame.add(back * (p - shift));
    if (s < found.least_distance) found.least_distance = s, found.deepest_lps_mm = pose_y.apply(p);
  };
  constexpr float kUnsampled = std::numeric_limits<float>::max();
  std::vector<float> at_vertex(x.vertices().size(), kUnsampled);
  for (size_t q = 0; q < queue.size(); ++q) {
    const Triangle& tri = x.triangles()[queue[q]];
    Vec3 corner[3];
    bool inside = false;
    for (int e = 0; e < 3; ++e) {
      const uint32_t v = tri[static_cast<size_t>(e)];
      corner[e] = rotation * x.vertices()[v] + shift;
      if (at_vertex[v] == kUnsampled) {
        at_vertex[v] = static_cast<float>(field.at(corner[e]));
        if (at_vertex[v] < 0) keep(corner[e], at_vertex[v]);
      }
      inside = inside || at_vertex[v] < 0;
    }
    const double longest =
        std::max({norm(corner[1] - corner[0]), norm(corner[2] - corner[1]), norm(corner[0] - corner[2])});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / h)));
    auto sample = [&](const Vec3& p) {
      const double s = field.at(p);
      if (s < 0) inside = true, keep(p, s);
    };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        if (!((i == 0 && j == 0) || i == n || j == n))  // the corners are sampled above
          sample(corner[0] + (static_cast<double>(i) / n) * (corner[1] - corner[0]) +
                 (static_cast<double>(j) / n) * (corner[2] - corner[0]));
    sample((1.0 / 3) * (corner[0] + corner[1] + corner[2]));
    if (every || !(inside || q < seed_count)) continue;
    x.forEachNeighbour(queue[q], [&](uint32_t t) {
      if (!queued[t]) queued[t] = 1, queue.push_back(t);
    });
  }
  return found;
}

// The share of a cell of size `cell` around a point at signed distance s that
// lies inside (exact for a plane through a cell seen face-on).
double shareInside(double s, double cell) { return std::clamp(0.5 - s / cell, 0.0, 1.0); }

// The volume inside both, sampled on a grid over `box` (a's frame); a
// cell that both surfaces cut counts by the product of its shares (the maximum of
// the two distances, the intersection's distance bound, overcounted the thin rim
// of two spheres 0.3 mm into each other by 6 %).
double overlapVolumeMm3(const SolidBone& a, const Pose& pose_a, const SolidBone& b, const Pose& pose_b, Box box,
                        int64_t samples) {
  const SignedDistanceField &field_a = a.distanceField(), &field_b = b.distanceField();
  const double margin = std::max(field_a.spacingMm(), field_b.spacingMm());
  box.add(box.low - Vec3{margin, margin, margin});
  box.add(box.high + Vec3{margin, margin, margin});
  const Mat3 rotation = transposed(pose_b.rotation) * pose_a.rotation;  // a's frame → b's
  const Vec3 shift = transposed(pose_b.rotation) * (pose_a.translation_mm - pose_b.translation_mm);
  const Vec3 extent = box.high - box.low;
  const double cell = std::cbrt(extent[0] * extent[1] * extent[2] / static_cast<double>(std::max<int64_t>(samples, 1)));
  int64_t n[3];
  Vec3 step{0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    n[d] = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(extent[d] / cell)));
    step[d] = extent[d] / static_cast<double>(n[d]);
  }
  const double mean_step = std::cbrt(step[0] * step[1] * step[2]);
  double inside_cells = 0;
  for (int64_t k = 0; k < n[2]; ++k)
    for (int64_t j = 0; j < n[1]; ++j)
      for (int64_t i = 0; i < n[0]; ++i) {
        const Vec3 p =
            box.low + Vec3{(static_cast<double>(i) + 0.5) * step[0], (static_cast<double>(j) + 0.5) * step[1],
                           (static_cast<double>(k) + 0.5) * step[2]};
        const double share_a = shareInside(field_a.at(p), mean_step);
        if (share_a == 0) continue;
        inside_cells += share_a * shareInside(field_b.at(rotation * p + shift), mean_step);
      }
  return inside_cells * step[0] * step[1] * step[2];
}

}  // namespace

SolidBone::SolidBone(std::vector<Vec3> vertices, std::vector<Triangle> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  first_around_.assign(vertices_.size() + 1, 0);
  for (const Triangle& t : triangles_)
    for (uint32_t v : t) ++first_around_[v + 1];
  for (size_t v = 0; v < vertices_.size(); ++v) first_around_[v + 1] += first_around_[v];
  around_.resize(first_around_.back());
  std::vector<uint32_t> filled(first_around_.begin(), first_around_.end() - 1);
  for (uint32_t t = 0; t < triangles_.size(); ++t)
    for (uint32_t v : triangles_[t]) around_[filled[v]++] = t;
}

const SignedDistanceField& SolidBone::distanceField() const {
  std::call_once(built_, [this] {
    field_ = std::make_unique<SignedDistanceField>(SignedDistanceField::fromMesh(vertices_, triangles_));
  });
  return *field_;
}

Penetration measurePenetration(const SolidBone& a, const Pose& pose_a, const SolidBone& b, const Pose& pose_b,
                               const std::vector<std::pair<uint32_t, uint32_t>>& crossing, bool a_inside_b,
                               bool b_inside_a, const PenetrationParams& params) {
  std::vector<uint32_t> seeds_a, seeds_b;
  for (const auto& [ta, tb] : crossing) seeds_a.push_back(ta), seeds_b.push_back(tb);
  Penetration result;
  if (crossing.empty() && !a_inside_b && !b_inside_a) return result;
  const SurfaceInside a_in_b = walkInside(a, pose_a, b, pose_b, seeds_a, a_inside_b);
  const SurfaceInside b_in_a = walkInside(b, pose_b, a, pose_a, seeds_b, b_inside_a);
  const bool on_a = a_in_b.least_distance <= b_in_a.least_distance;
  const SurfaceInside& deepest = on_a ? a_in_b : b_in_a;
  if (deepest.least_distance < 0) {
    result.depth_mm = -deepest.least_distance;
    result.deepest_lps_mm = deepest.deepest_lps_mm;
    result.deepest_on_a = on_a;
  }
  Box box = a_in_b.in_own_frame;  // both in a's frame
  box.add(b_in_a.in_other_frame);
  if (!box.empty()) result.overlap_ml = overlapVolumeMm3(a, pose_a, b, pose_b, box, params.volume_samples) / 1000;
  return result;
}

}  // namespace osteon::collision
