#include "segmentation/LabelCleanup.h"

#include <algorithm>
#include <map>

namespace osteon::segmentation {
namespace {

struct Box3 {
  Index3 lo, hi;  // inclusive

  int64_t voxelCount() const { return (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1); }
  // Index of a volume voxel in an array covering just this box.
  size_t local(const VolumeGeometry& g, int64_t v) const {
    const int64_t w = g.size[0], h = g.size[1];
    const int64_t x = v % w - lo[0], y = (v / w) % h - lo[1], z = v / (w * h) - lo[2];
    return static_cast<size_t>((z * (hi[1] - lo[1] + 1) + y) * (hi[0] - lo[0] + 1) + x);
  }
};

// Breadth-first search over 6-neighbours inside a box.
template <class Accept, class Visit>
void flood6(const VolumeGeometry& g, const Box3& box, std::vector<int64_t>& queue, Accept&& accept, Visit&& visit) {
  const int64_t w = g.size[0], h = g.size[1];
  for (size_t next = 0; next < queue.size(); ++next) {
    const int64_t v = queue[next];
    const int64_t x = v % w, y = (v / w) % h, z = v / (w * h);
    auto step = [&](bool inside, int64_t n) {
      if (inside && accept(n)) {
        visit(n);
        queue.push_back(n);
      }
    };
    step(x > box.lo[0], v - 1);
    step(x < box.hi[0], v + 1);
    step(y > box.lo[1], v - w);
    step(y < box.hi[1], v + w);
    step(z > box.lo[2], v - w * h);
    step(z < box.hi[2], v + w * h);
  }
}

template <class Body>
void forEachInBox(const VolumeGeometry& g, const Box3& b, Body&& body) {
  for (int64_t z = b.lo[2]; z <= b.hi[2]; ++z)
    for (int64_t y = b.lo[1]; y <= b.hi[1]; ++y)
      for (int64_t x = b.lo[0]; x <= b.hi[0]; ++x) body(g.offset(x, y, z), x, y, z);
}

int64_t keepLargestPiece(RegionVolume& regions, RegionId id, const Box3& box, const std::vector<int64_t>& seeds) {
  const VolumeGeometry& g = regions.geometry;
  std::vector<int32_t> piece(static_cast<size_t>(box.voxelCount()), 0);
  std::vector<int64_t> sizes{0};
  std::vector<int64_t> queue;
  forEachInBox(g, box, [&](int64_t v, int64_t, int64_t, int64_t) {
    if (regions.voxels[static_cast<size_t>(v)] != id || piece[box.local(g, v)] != 0) return;
    const int32_t n = static_cast<int32_t>(sizes.size());
    queue.assign(1, v);
    piece[box.local(g, v)] = n;
    flood6(
        g, box, queue,
        [&](int64_t u) { return regions.voxels[static_cast<size_t>(u)] == id && piece[box.local(g, u)] == 0; },
        [&](int64_t u) { piece[box.local(g, u)] = n; });
    sizes.push_back(static_cast<int64_t>(queue.size()));
  });
  std::vector<uint8_t> keep(sizes.size(), 0);
  keep[static_cast<size_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin())] = 1;
  for (int64_t s : seeds)
    if (regions.voxels[static_cast<size_t>(s)] == id) keep[static_cast<size_t>(piece[box.local(g, s)])] = 1;
  int64_t removed = 0;
  forEachInBox(g, box, [&](int64_t v, int64_t, int64_t, int64_t) {
    const int32_t p = piece[box.local(g, v)];
    if (p != 0 && !keep[static_cast<size_t>(p)]) {
      regions.voxels[static_cast<size_t>(v)] = 0;
      ++removed;
    }
  });
  return removed;
}

int64_t fillCavities(RegionVolume& regions, RegionId id, const Box3& box) {
  const VolumeGeometry& g = regions.geometry;
  std::vector<uint8_t> reached(static_cast<size_t>(box.voxelCount()), 0);
  std::vector<int64_t> queue;
  forEachInBox(g, box, [&](int64_t v, int64_t x, int64_t y, int64_t z) {
    const bool on_face =
        x == box.lo[0] || x == box.hi[0] || y == box.lo[1] || y == box.hi[1] || z == box.lo[2] || z == box.hi[2];
    if (on_face && regions.voxels[static_cast<size_t>(v)] != id) {
      reached[box.local(g, v)] = 1;
      queue.push_back(v);
    }
  });
  flood6(
      g, box, queue,
      [&](int64_t u) { return !reached[box.local(g, u)] && regions.voxels[static_cast<size_t>(u)] != id; },
      [&](int64_t u) { reached[box.local(g, u)] = 1; });
  int64_t filled = 0;
  forEachInBox(g, box, [&](int64_t v, int64_t, int64_t, int64_t) {
    RegionId& r = regions.voxels[static_cast<size_t>(v)];
    if (r == 0 && !reached[box.local(g, v)]) {
      r = id;
      ++filled;
    }
  });
  return filled;
}

}  // namespace

CleanupReport keepLargestPieceAndFillCavities(RegionVolume& regions, const std::vector<std::vector<int64_t>>& seeds) {
  const VolumeGeometry& g = regions.geometry;
  std::map<RegionId, Box3> boxes;
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const RegionId id = regions.voxels[static_cast<size_t>(g.offset(x, y, z))];
        if (id == 0) continue;
        auto [it, fresh] = boxes.try_emplace(id, Box3{{x, y, z}, {x, y, z}});
        if (!fresh)
          for (int a = 0; a < 3; ++a) {
            const int64_t c = a == 0 ? x : a == 1 ? y : z;
            it->second.lo[a] = std::min(it->second.lo[a], c);
            it->second.hi[a] = std::max(it->second.hi[a], c);
          }
      }
  // All fragments go first: removing one could otherwise open a cavity in a bone
  // already processed.
  CleanupReport report;
  static const std::vector<int64_t> none;
  for (const auto& [id, box] : boxes)
    report.fragment_voxels_removed += keepLargestPiece(regions, id, box, id < seeds.size() ? seeds[id] : none);
  for (const auto& [id, box] : boxes) {
    Box3 grown = box;  // one voxel of margin, so the outside can flow around the bone
    for (int a = 0; a < 3; ++a) {
      grown.lo[a] = std::max<int64_t>(0, grown.lo[a] - 1);
      grown.hi[a] = std::min<int64_t>(g.size[a] - 1, grown.hi[a] + 1);
    }
    report.cavity_voxels_filled += fillCavities(regions, id, grown);
  }
  return report;
}

}  // namespace osteon::segmentation
