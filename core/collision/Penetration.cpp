#include "collision/Penetration.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace osteon::collision {
namespace {

// Six times the signed volume of the tetrahedron (origin, a, b, c).
double sixTetra(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

// Six times the signed volume that the part of triangle (p0, p1, p2) where the
// field is negative (s0, s1, s2 at its corners, linear between them) spans with
// the origin.
double sixTetraInside(const Vec3& p0, const Vec3& p1, const Vec3& p2, double s0, double s1, double s2) {
  const bool in0 = s0 < 0, in1 = s1 < 0, in2 = s2 < 0;
  const int inside = in0 + in1 + in2;
  if (inside == 0) return 0;
  if (inside == 3) return sixTetra(p0, p1, p2);
  auto cut = [](const Vec3& a, const Vec3& b, double sa, double sb) { return a + (sa / (sa - sb)) * (b - a); };
  // Rotate so that corner 0 is the odd one out (alone inside, or alone outside),
  // keeping the winding.
  const Vec3 *a = &p0, *b = &p1, *c = &p2;
  double sa = s0, sb = s1, sc = s2;
  if (in1 != in0 && in1 != in2)
    a = &p1, b = &p2, c = &p0, sa = s1, sb = s2, sc = s0;
  else if (in2 != in0 && in2 != in1)
    a = &p2, b = &p0, c = &p1, sa = s2, sb = s0, sc = s1;
  const Vec3 ab = cut(*a, *b, sa, sb), ac = cut(*a, *c, sa, sc);
  if (sa < 0) return sixTetra(*a, ab, ac);             // a corner inside: a triangle
  return sixTetra(ab, *b, *c) + sixTetra(ab, *c, ac);  // a corner outside: a quadrilateral
}

// Walks x's surface, from the `seeds` triangles (or every triangle when `every`)
// over the triangles with a sample inside y, each sampled on a grid of
// sub-triangles at most y's field spacing across (its corners once, however many
// triangles share them). `origin_lps_mm`: the point the volume is taken about.
SurfaceInside walkInside(const SolidBone& x, const Pose& pose_x, const SolidBone& y, const Pose& pose_y,
                         const std::vector<uint32_t>& seeds, bool every, const Vec3& origin_lps_mm,
                         WalkScratch& scratch) {
  const SignedDistanceField& field = y.distanceField();
  const double h = field.spacingMm();
  const Mat3 to_y = transposed(pose_y.rotation);
  const Mat3 rotation = to_y * pose_x.rotation;  // x's frame → y's
  const Vec3 shift = to_y * (pose_x.translation_mm - pose_y.translation_mm);
  const Vec3 origin = to_y * (origin_lps_mm - pose_y.translation_mm);  // in y's frame
  const size_t count = x.triangles().size();
  if (++scratch.stamp == 0 || scratch.queued_at.size() < count || scratch.sampled_at.size() < x.vertices().size()) {
    // A new stamp no entry holds: on wrap-around, or for a larger bone, start clean.
    scratch.stamp = 1;
    scratch.queued_at.assign(std::max(count, scratch.queued_at.size()), 0);
    scratch.sampled_at.assign(std::max(x.vertices().size(), scratch.sampled_at.size()), 0);
    scratch.vertex_value.resize(scratch.sampled_at.size());
  }
  const uint32_t stamp = scratch.stamp;
  std::vector<uint32_t>& queue = scratch.queue;
  queue.clear();
  if (every) {
    queue.resize(count);
    for (uint32_t t = 0; t < count; ++t) queue[t] = t;
  } else {
    for (uint32_t t : seeds)
      if (t < count && scratch.queued_at[t] != stamp) scratch.queued_at[t] = stamp, queue.push_back(t);
  }
  const size_t seed_count = queue.size();
  SurfaceInside found;
  std::vector<Vec3>& points = scratch.points;
  std::vector<double>& values = scratch.values;
  for (size_t q = 0; q < queue.size(); ++q) {
    const Triangle& tri = x.triangles()[queue[q]];
    Vec3 corner[3];
    double corner_value[3];
    for (int e = 0; e < 3; ++e) {
      const uint32_t v = tri[static_cast<size_t>(e)];
      corner[e] = rotation * x.vertices()[v] + shift - origin;
      if (scratch.sampled_at[v] != stamp)
        scratch.sampled_at[v] = stamp, scratch.vertex_value[v] = static_cast<float>(field.at(corner[e] + origin));
      corner_value[e] = scratch.vertex_value[v];
    }
    const double longest =
        std::max({norm(corner[1] - corner[0]), norm(corner[2] - corner[1]), norm(corner[0] - corner[2])});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / h)));
    // Grid point (i, j) = corner 0 + i/n · (corner 1 − corner 0) + j/n · (corner 2 − corner 0).
    auto index = [n](int i, int j) { return static_cast<size_t>(j * (n + 1) - j * (j - 1) / 2 + i); };
    points.resize(static_cast<size_t>((n + 1) * (n + 2) / 2));
    values.resize(points.size());
    bool inside = false;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i + j <= n; ++i) {
        const size_t g = index(i, j);
        points[g] = corner[0] + (static_cast<double>(i) / n) * (corner[1] - corner[0]) +
                    (static_cast<double>(j) / n) * (corner[2] - corner[0]);
        values[g] = i == 0 && j == 0 ? corner_value[0]
                    : i == n         ? corner_value[1]
                    : j == n         ? corner_value[2]
                                     : field.at(points[g] + origin);
        if (values[g] < 0) {
          inside = true;
          if (values[g] < found.least_distance)
            found.least_distance = values[g], found.deepest_lps_mm = pose_y.apply(points[g] + origin);
        }
      }
    if (inside)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i + j < n; ++i) {
          const size_t a = index(i, j), b = index(i + 1, j), c = index(i, j + 1);
          found.six_volume += sixTetraInside(points[a], points[b], points[c], values[a], values[b], values[c]);
          if (i + j + 1 < n) {
            const size_t d = index(i + 1, j + 1);
            found.six_volume += sixTetraInside(points[b], points[d], points[c], values[b], values[d], values[c]);
          }
        }
    if (every || !(inside || q < seed_count)) continue;
    x.forEachNeighbour(queue[q], [&](uint32_t t) {
      if (scratch.queued_at[t] != stamp) scratch.queued_at[t] = stamp, queue.push_back(t);
    });
  }
  if (x.inwardFacing()) found.six_volume = -found.six_volume;
  return found;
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
  double six_volume = 0;
  const Vec3 origin = vertices_.empty() ? Vec3{0, 0, 0} : vertices_[0];
  for (uint32_t t = 0; t < triangles_.size(); ++t) {
    for (uint32_t v : triangles_[t]) around_[filled[v]++] = t;
    six_volume += sixTetra(vertices_[triangles_[t][0]] - origin, vertices_[triangles_[t][1]] - origin,
                           vertices_[triangles_[t][2]] - origin);
  }
  inward_facing_ = six_volume < 0;
}

const SignedDistanceField& SolidBone::distanceField() const {
  std::call_once(built_, [this] {
    field_ = std::make_unique<SignedDistanceField>(SignedDistanceField::fromMesh(vertices_, triangles_));
  });
  return *field_;
}

SurfaceInside measureSurfaceInside(OverlapSide side, const SolidBone& a, const Pose& pose_a, const SolidBone& b,
                                   const Pose& pose_b, const std::vector<std::pair<uint32_t, uint32_t>>& crossing,
                                   bool a_inside_b, bool b_inside_a, WalkScratch& scratch) {
  if (crossing.empty() && !a_inside_b && !b_inside_a) return {};
  std::vector<uint32_t> seeds;
  for (const auto& [ta, tb] : crossing) seeds.push_back(side == OverlapSide::kAInsideB ? ta : tb);
  // Near the overlap, so that the two open parts' volumes do not cancel large terms.
  const Triangle& near = a.triangles()[crossing.empty() ? 0 : crossing[0].first];
  const Vec3 origin = pose_a.apply(a.vertices()[near[0]]);
  if (side == OverlapSide::kAInsideB) return walkInside(a, pose_a, b, pose_b, seeds, a_inside_b, origin, scratch);
  return walkInside(b, pose_b, a, pose_a, seeds, b_inside_a, origin, scratch);
}

Penetration combineSides(const SurfaceInside& a_in_b, const SurfaceInside& b_in_a) {
  Penetration result;
  const bool on_a = a_in_b.least_distance <= b_in_a.least_distance;
  const SurfaceInside& deepest = on_a ? a_in_b : b_in_a;
  if (deepest.least_distance < 0) {
    result.depth_mm = -deepest.least_distance;
    result.deepest_lps_mm = deepest.deepest_lps_mm;
    result.deepest_on_a = on_a;
  }
  // The overlap's boundary is a's surface inside b and b's inside a: by the
  // divergence theorem its volume is the sum of what each part spans with one origin.
  result.overlap_ml = std::max(0.0, (a_in_b.six_volume + b_in_a.six_volume) / 6) / 1000;
  return result;
}

Penetration measurePenetration(const SolidBone& a, const Pose& pose_a, const SolidBone& b, const Pose& pose_b,
                               const std::vector<std::pair<uint32_t, uint32_t>>& crossing, bool a_inside_b,
                               bool b_inside_a) {
  WalkScratch scratch;
  const SurfaceInside a_in_b =
      measureSurfaceInside(OverlapSide::kAInsideB, a, pose_a, b, pose_b, crossing, a_inside_b, b_inside_a, scratch);
  const SurfaceInside b_in_a =
      measureSurfaceInside(OverlapSide::kBInsideA, a, pose_a, b, pose_b, crossing, a_inside_b, b_inside_a, scratch);
  return combineSides(a_in_b, b_in_a);
}

}  // namespace osteon::collision
