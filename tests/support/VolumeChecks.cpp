#include "support/VolumeChecks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace osteon::test {

std::vector<int32_t> labelComponents(const VolumeGeometry& g, const std::vector<bool>& mask, int32_t& count) {
  std::vector<int32_t> ids(mask.size(), 0);
  std::vector<int64_t> stack;
  count = 0;
  const int64_t nx = g.size[0], ny = g.size[1], nz = g.size[2];
  for (int64_t start = 0; start < static_cast<int64_t>(mask.size()); ++start) {
    if (!mask[start] || ids[start]) continue;
    ids[start] = ++count;
    stack.push_back(start);
    while (!stack.empty()) {
      const int64_t o = stack.back();
      stack.pop_back();
      const int64_t i = o % nx, j = (o / nx) % ny, k = o / (nx * ny);
      const int64_t neighbours[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                                        {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& n : neighbours) {
        if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= nx || n[1] >= ny || n[2] >= nz) continue;
        const int64_t q = (n[2] * ny + n[1]) * nx + n[0];
        if (mask[q] && !ids[q]) {
          ids[q] = count;
          stack.push_back(q);
        }
      }
    }
  }
  return ids;
}

double dice(const LabelImage& a, uint8_t la, const LabelImage& b, uint8_t lb) {
  int64_t both = 0, in_a = 0, in_b = 0;
  for (size_t v = 0; v < a.voxels.size(); ++v) {
    const bool x = a.voxels[v] == la, y = b.voxels[v] == lb;
    both += x && y;
    in_a += x;
    in_b += y;
  }
  return in_a + in_b == 0 ? 0.0 : 2.0 * static_cast<double>(both) / static_cast<double>(in_a + in_b);
}

int64_t countCavities(const LabelImage& labels, uint8_t label) {
  const VolumeGeometry& g = labels.geometry;
  std::vector<bool> other(labels.voxels.size());
  for (size_t v = 0; v < other.size(); ++v) other[v] = labels.voxels[v] != label;
  int32_t count = 0;
  const std::vector<int32_t> ids = labelComponents(g, other, count);
  std::vector<bool> touches_border(static_cast<size_t>(count) + 1, false);
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i)
        if (i == 0 || j == 0 || k == 0 || i == g.size[0] - 1 || j == g.size[1] - 1 || k == g.size[2] - 1)
          touches_border[static_cast<size_t>(ids[static_cast<size_t>(g.offset(i, j, k))])] = true;
  int64_t cavities = 0;
  for (int32_t c = 1; c <= count; ++c) cavities += !touches_border[static_cast<size_t>(c)];
  return cavities;
}

LabelImage cropAroundLabel(const LabelImage& labels, uint8_t label) {
  const VolumeGeometry& g = labels.geometry;
  Index3 lo{g.size[0], g.size[1], g.size[2]}, hi{-1, -1, -1};
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i)
        if (labels.at(i, j, k) == label) {
          const Index3 v{i, j, k};
          for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
        }
  VolumeGeometry crop;
  if (hi[0] < 0) return LabelImage(crop);
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max<int64_t>(0, lo[a] - 1);
    hi[a] = std::min<int64_t>(g.size[a] - 1, hi[a] + 1);
    crop.size[a] = hi[a] - lo[a] + 1;
  }
  LabelImage out(crop, 0);
  for (int64_t k = 0; k < crop.size[2]; ++k)
    for (int64_t j = 0; j < crop.size[1]; ++j)
      for (int64_t i = 0; i < crop.size[0]; ++i)
        out.at(i, j, k) = labels.at(lo[0] + i, lo[1] + j, lo[2] + k) == label ? 1 : 0;
  return out;
}

double minimumGapMm(const LabelImage& labels, uint8_t a, uint8_t b) {
  // Bucket the boundary voxels of `a` in a grid of 4 mm cells, then look up the
  // cells around each boundary voxel of `b`.
  const VolumeGeometry& g = labels.geometry;
  constexpr double kCell = 4.0;
  auto boundary = [&](uint8_t label) {
    std::vector<Vec3> points;
    for (int64_t k = 0; k < g.size[2]; ++k)
      for (int64_t j = 0; j < g.size[1]; ++j)
        for (int64_t i = 0; i < g.size[0]; ++i) {
          if (labels.at(i, j, k) != label) continue;
          bool edge = false;
          const int64_t n[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k},
                                   {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
          for (const auto& q : n)
            edge = edge || !g.contains({q[0], q[1], q[2]}) || labels.at(q[0], q[1], q[2]) != label;
          if (edge) points.push_back(g.indexToLps({double(i), double(j), double(k)}));
        }
    return points;
  };
  const std::vector<Vec3> pa = boundary(a), pb = boundary(b);
  auto key = [&](const Vec3& p, int dx, int dy, int dz) {
    const int64_t x = static_cast<int64_t>(std::floor(p[0] / kCell)) + dx;
    const int64_t y = static_cast<int64_t>(std::floor(p[1] / kCell)) + dy;
    const int64_t z = static_cast<int64_t>(std::floor(p[2] / kCell)) + dz;
    return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
  };
  std::unordered_multimap<int64_t, size_t> grid;
  for (size_t i = 0; i < pa.size(); ++i) grid.emplace(key(pa[i], 0, 0, 0), i);
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& p : pb)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto range = grid.equal_range(key(p, dx, dy, dz));
          for (auto it = range.first; it != range.second; ++it) best = std::min(best, norm(pa[it->second] - p));
        }
  return best;
}

double reducedDice(const LabelImage& broken, uint8_t bone, const std::vector<PieceReduction>& pieces,
                   const LabelImage& intact, uint8_t whole) {
  const VolumeGeometry& g = broken.geometry;
  // Each voxel of the reduced bone: what stays of it, or a piece whose displaced
  // voxel (the reduction's inverse of this point) holds it.
  std::vector<std::pair<uint8_t, Pose>> displaced;
  for (const PieceReduction& p : pieces) {
    const Mat3 inverse = transposed(p.reduction.rotation);
    displaced.emplace_back(p.label, Pose{inverse, -1.0 * (inverse * p.reduction.translation_mm)});
  }
  int64_t both = 0, reduced = 0, truth = 0;
  for (int64_t k = 0; k < g.size[2]; ++k)
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i) {
        bool in = broken.at(i, j, k) == bone;
        if (!in) {
          const Vec3 p = g.indexToLps({double(i), double(j), double(k)});
          for (const auto& [label, pose] : displaced) {
            const Vec3 idx = g.lpsToIndex(pose.apply(p));
            const Index3 v{std::llround(idx[0]), std::llround(idx[1]), std::llround(idx[2])};
            if ((in = g.contains(v) && broken.at(v[0], v[1], v[2]) == label)) break;
          }
        }
        const bool t = intact.at(i, j, k) == whole;
        reduced += in;
        truth += t;
        both += in && t;
      }
  return reduced + truth == 0 ? 0 : 2.0 * static_cast<double>(both) / static_cast<double>(reduced + truth);
}

}  // namespace osteon::test
