#include "mesh/OwnSide.h"

#include <algorithm>
#include <cmath>

#include "common/DistanceTransform.h"
#include "common/Parallel.h"

namespace osteon::mesh {

OwnSideField::OwnSideField(const LabelImage& labels, uint8_t value, const LabelBox& box, int margin_voxels) {
  const VolumeGeometry& g = labels.geometry;
  if (box.empty()) return;  // no such label: nothing to keep
  Index3 lo = box.lo, hi = box.hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max<int64_t>(0, lo[a] - margin_voxels);
    hi[a] = std::min<int64_t>(g.size[a] - 1, hi[a] + margin_voxels);
  }
  crop_ = g;
  for (int a = 0; a < 3; ++a) crop_.size[a] = hi[a] - lo[a] + 1;
  crop_.origin_lps_mm =
      g.indexToLps({static_cast<double>(lo[0]), static_cast<double>(lo[1]), static_cast<double>(lo[2])});
  // 1 where not this label (the transform gives the distance to this label's
  // nearest voxel centre), and 1 where not another label.
  Volume<uint8_t> not_own(crop_, 1), not_other(crop_, 1);
  for (int64_t k = 0; k < crop_.size[2]; ++k)
    for (int64_t j = 0; j < crop_.size[1]; ++j)
      for (int64_t i = 0; i < crop_.size[0]; ++i) {
        const uint8_t v = labels.at(lo[0] + i, lo[1] + j, lo[2] + k);
        const size_t n = static_cast<size_t>(crop_.offset(i, j, k));
        not_own.voxels[n] = v != value;
        not_other.voxels[n] = v == 0 || v == value;
        touches_others_ = touches_others_ || (v != 0 && v != value);
      }
  const double finest = std::min({g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2]});
  cap_mm_ = static_cast<float>(margin_voxels * finest);
  if (!touches_others_) return;
  const std::vector<float> to_own = squaredDistanceToOutside(not_own);
  const std::vector<float> to_other = squaredDistanceToOutside(not_other);
  side_.resize(to_own.size());
  for (size_t n = 0; n < side_.size(); ++n)
    side_[n] = std::clamp(std::sqrt(to_other[n]) - std::sqrt(to_own[n]), -cap_mm_, cap_mm_);
}

double OwnSideField::at(const Vec3& lps) const {
  if (side_.empty()) return cap_mm_;
  const Vec3 u = crop_.lpsToIndex(lps);
  int64_t i[3];
  double t[3];
  for (int a = 0; a < 3; ++a) {
    if (u[a] < 0 || u[a] > static_cast<double>(crop_.size[a] - 1)) return cap_mm_;
    i[a] = std::min(static_cast<int64_t>(u[a]), std::max<int64_t>(crop_.size[a] - 2, 0));
    t[a] = crop_.size[a] > 1 ? u[a] - static_cast<double>(i[a]) : 0;
  }
  auto node = [&](int di, int dj, int dk) {
    const int64_t x = std::min(i[0] + di, crop_.size[0] - 1), y = std::min(i[1] + dj, crop_.size[1] - 1),
                  z = std::min(i[2] + dk, crop_.size[2] - 1);
    return static_cast<double>(side_[static_cast<size_t>(crop_.offset(x, y, z))]);
  };
  auto along_x = [&](int dj, int dk) { return (1 - t[0]) * node(0, dj, dk) + t[0] * node(1, dj, dk); };
  const double low = (1 - t[1]) * along_x(0, 0) + t[1] * along_x(1, 0);
  const double high = (1 - t[1]) * along_x(0, 1) + t[1] * along_x(1, 1);
  return (1 - t[2]) * low + t[2] * high;
}

Vec3 OwnSideField::gradient(const Vec3& lps) const {
  const double step = 0.25 * std::min({crop_.spacing_mm[0], crop_.spacing_mm[1], crop_.spacing_mm[2]});
  Vec3 g{0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    Vec3 e{0, 0, 0};
    e[a] = step;
    g[a] = (at(lps + e) - at(lps - e)) / (2 * step);
  }
  return g;
}

namespace {

Vec3 positionOf(const TriangleMesh& mesh, uint32_t v) {
  const Point3f& p = mesh.positions[v];
  return {p[0], p[1], p[2]};
}

// Each vertex closer than gap_mm moves along the gradient until it is not.
void keepVerticesOnOwnSide(TriangleMesh& mesh, const OwnSideField& field, double gap_mm, std::vector<uint8_t>& moved) {
  constexpr int64_t kBlock = 4096;
  const auto n = static_cast<int64_t>(mesh.positions.size());
  parallelFor(0, (n + kBlock - 1) / kBlock, [&](int64_t block) {
    for (int64_t v = block * kBlock; v < std::min(n, (block + 1) * kBlock); ++v) {
      Vec3 q = positionOf(mesh, static_cast<uint32_t>(v));
      double s = field.at(q);
      if (s >= gap_mm) continue;
      for (int step = 0; step < 6 && s < gap_mm; ++step) {
        const Vec3 g = field.gradient(q);
        const double g2 = osteon::dot(g, g);
        if (g2 < 1e-6) break;  // flat: a point equally far from both, nowhere to go
        q = q + ((gap_mm - s) / g2) * g;
        s = field.at(q);
      }
      mesh.positions[static_cast<size_t>(v)] = {static_cast<float>(q[0]), static_cast<float>(q[1]),
                                                static_cast<float>(q[2])};
      moved[static_cast<size_t>(v)] = 1;
    }
  });
}

// A triangle's inside can reach across where its corners do not: on slices 3 mm
// apart the real CT's smoothed triangles are long, and the boundary between two
// labels bends at every slice. Each triangle near the boundary is sampled at most
// half a voxel apart; where a sample lies closer than `inner_gap`, the triangle's
// corners move together (so every point of it moves alike) until it does not; a
// few passes, since corners are shared.
void keepTrianglesOnOwnSide(TriangleMesh& mesh, const OwnSideField& field, double inner_gap,
                            std::vector<uint8_t>& moved) {
  const Vec3& spacing = field.spacingMm();
  const double sample_mm = 0.5 * std::min({spacing[0], spacing[1], spacing[2]});
  std::vector<Vec3> push(mesh.positions.size());
  for (int pass = 0; pass < 8; ++pass) {
    std::fill(push.begin(), push.end(), Vec3{0, 0, 0});
    bool pushed = false;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const Vec3 c[3] = {positionOf(mesh, mesh.indices[t]), positionOf(mesh, mesh.indices[t + 1]),
                         positionOf(mesh, mesh.indices[t + 2])};
      const double longest = std::max({norm(c[1] - c[0]), norm(c[2] - c[1]), norm(c[0] - c[2])});
      // The side value changes by at most 2 per mm and every point of a triangle lies
      // within 0.58 of its longest edge of a corner: corners this far in keep it all in.
      if (std::min({field.at(c[0]), field.at(c[1]), field.at(c[2])}) >= inner_gap + 1.2 * longest) continue;
      const int divisions = std::max(1, static_cast<int>(std::ceil(longest / sample_mm)));
      double least = inner_gap;
      Vec3 worst{0, 0, 0};
      for (int i = 0; i <= divisions; ++i)
        for (int j = 0; i + j <= divisions; ++j) {
          const Vec3 p = c[0] + (static_cast<double>(i) / divisions) * (c[1] - c[0]) +
                         (static_cast<double>(j) / divisions) * (c[2] - c[0]);
          const double s = field.at(p);
          if (s < least) least = s, worst = p;
        }
      if (least >= inner_gap) continue;
      const Vec3 g = field.gradient(worst);
      const double g2 = osteon::dot(g, g);
      if (g2 < 1e-6) continue;
      const Vec3 step = ((inner_gap - least) / g2) * g;
      for (int e = 0; e < 3; ++e) {
        Vec3& v = push[mesh.indices[t + static_cast<size_t>(e)]];
        if (osteon::dot(step, step) > osteon::dot(v, v)) v = step;
      }
      pushed = true;
    }
    if (!pushed) return;
    for (size_t v = 0; v < push.size(); ++v) {
      if (push[v][0] == 0 && push[v][1] == 0 && push[v][2] == 0) continue;
      Point3f& p = mesh.positions[v];
      p = {p[0] + static_cast<float>(push[v][0]), p[1] + static_cast<float>(push[v][1]),
           p[2] + static_cast<float>(push[v][2])};
      moved[v] = 1;
    }
  }
}

}  // namespace

size_t keepOnOwnSide(TriangleMesh& mesh, const OwnSideField& field, double gap_mm) {
  if (!field.touchesOthers()) return 0;
  std::vector<uint8_t> moved(mesh.positions.size(), 0);
  keepVerticesOnOwnSide(mesh, field, gap_mm, moved);
  keepTrianglesOnOwnSide(mesh, field, 0.5 * gap_mm, moved);
  return static_cast<size_t>(std::count(moved.begin(), moved.end(), 1));
}

}  // namespace osteon::mesh
