#include "segmentation/BoneStructures.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "common/DistanceTransform.h"
#include "common/Parallel.h"
#include "detail/ItkDistanceWatershed.h"

namespace osteon::segmentation {
namespace {

struct Contact {
  uint32_t a = 0, b = 0;
  float depth = 0;  // the deepest point of the contact, mm
};

// Every pair of touching basins (26-connected) and the depth of their contact:
// the largest over their touching voxel pairs of the shallower voxel's depth.
std::vector<Contact> contactsBetween(const std::vector<uint32_t>& basin, const std::vector<float>& depth,
                                     const VolumeGeometry& g) {
  std::unordered_map<uint64_t, float> deepest;
  // The 13 forward neighbours of the 26: each touching pair is seen once.
  std::vector<Index3> forward;
  for (int64_t dz = -1; dz <= 1; ++dz)
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dx = -1; dx <= 1; ++dx)
        if (dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)))) forward.push_back({dx, dy, dz});
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        const int64_t v = g.offset(x, y, z);
        const uint32_t a = basin[static_cast<size_t>(v)];
        if (a == 0) continue;
        for (const Index3& d : forward) {
          const Index3 n{x + d[0], y + d[1], z + d[2]};
          if (!g.contains(n)) continue;
          const int64_t w = g.offset(n[0], n[1], n[2]);
          const uint32_t b = basin[static_cast<size_t>(w)];
          if (b == 0 || b == a) continue;
          const uint64_t key = (uint64_t{std::min(a, b)} << 32) | std::max(a, b);
          const float deep = std::min(depth[static_cast<size_t>(v)], depth[static_cast<size_t>(w)]);
          auto [it, inserted] = deepest.emplace(key, deep);
          if (!inserted) it->second = std::max(it->second, deep);
        }
      }
  std::vector<Contact> contacts;
  contacts.reserve(deepest.size());
  for (const auto& [key, d] : deepest)
    contacts.push_back({static_cast<uint32_t>(key >> 32), static_cast<uint32_t>(key & 0xffffffffu), d});
  // Deepest first; ties by ids, so the merging is the same on every run.
  std::sort(contacts.begin(), contacts.end(), [](const Contact& l, const Contact& r) {
    if (l.depth != r.depth) return l.depth > r.depth;
    return l.a != r.a ? l.a < r.a : l.b < r.b;
  });
  return contacts;
}

// The structures of a mask that fills its own box, with each voxel's depth (mm).
BoneStructures structuresInBox(const Volume<uint8_t>& filled_mask, const std::vector<float>& depth,
                               const StructureOptions& options) {
  const VolumeGeometry& g = filled_mask.geometry;
  const std::vector<uint32_t> basin = detail::runItkDistanceWatershed(depth, filled_mask.voxels, g.size.data());
  uint32_t basins = 0;
  for (uint32_t b : basin) basins = std::max(basins, b);

  std::vector<float> peak(size_t{basins} + 1, 0.0f);
  for (size_t v = 0; v < basin.size(); ++v) peak[basin[v]] = std::max(peak[basin[v]], depth[v]);
  std::vector<uint32_t> parent(size_t{basins} + 1);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Contact& c : contactsBetween(basin, depth, g)) {
    const uint32_t ra = find(c.a), rb = find(c.b);
    if (ra == rb) continue;
    if (c.depth < options.merge_ratio * std::min(peak[ra], peak[rb])) continue;
    parent[ra] = rb;
    peak[rb] = std::max(peak[ra], peak[rb]);
  }
  BoneStructures out;
  std::vector<uint32_t> number(size_t{basins} + 1, 0);
  for (uint32_t b = 1; b <= basins; ++b)
    if (find(b) == b) number[b] = ++out.count;
  out.ids = Volume<uint32_t>(g, 0);
  for (size_t v = 0; v < basin.size(); ++v)
    if (basin[v]) out.ids.voxels[v] = number[find(basin[v])];
  return out;
}

// The mask's 26-connected pieces: each voxel's piece (1..), and each piece's box.
std::vector<IndexBox> piecesOf(const Volume<uint8_t>& mask, std::vector<uint32_t>& piece) {
  const VolumeGeometry& g = mask.geometry;
  piece.assign(mask.voxels.size(), 0);
  std::vector<IndexBox> boxes{IndexBox{}};
  std::vector<int64_t> queue;
  for (int64_t start = 0; start < g.voxelCount(); ++start) {
    if (!mask.voxels[static_cast<size_t>(start)] || piece[static_cast<size_t>(start)]) continue;
    const uint32_t id = static_cast<uint32_t>(boxes.size());
    IndexBox box;
    queue.assign(1, start);
    piece[static_cast<size_t>(start)] = id;
    for (size_t next = 0; next < queue.size(); ++next) {
      const Index3 at = g.indexOf(queue[next]);
      box.include(at);
      for (int64_t dz = -1; dz <= 1; ++dz)
        for (int64_t dy = -1; dy <= 1; ++dy)
          for (int64_t dx = -1; dx <= 1; ++dx) {
            const Index3 n{at[0] + dx, at[1] + dy, at[2] + dz};
            if (!g.contains(n)) continue;
            const size_t w = static_cast<size_t>(g.offset(n[0], n[1], n[2]));
            if (mask.voxels[w] && !piece[w]) piece[w] = id, queue.push_back(static_cast<int64_t>(w));
          }
    }
    boxes.push_back(box);
  }
  return boxes;
}

}  // namespace

// Each 26-connected piece of the mask (a bone or bones touching) on its own box,
// two at a time: no basin, contact or structure spans two pieces, and each
// voxel's depth is the whole mask's, so the result is the same as on one box
// around them all, in less work (ITK's watershed is single-threaded, and the
// pieces' boxes hold far less background).
BoneStructures boneStructures(const Volume<uint8_t>& filled_mask, const StructureOptions& options) {
  const VolumeGeometry& g = filled_mask.geometry;
  BoneStructures out;
  out.ids = Volume<uint32_t>(g, 0);
  std::vector<float> depth = squaredDistanceToOutside(filled_mask);
  for (float& d : depth) d = std::sqrt(d);
  std::vector<uint32_t> piece;
  const std::vector<IndexBox> boxes = piecesOf(filled_mask, piece);
  std::vector<BoneStructures> inner(boxes.size());
  std::vector<IndexBox> grown(boxes.size());
  parallelFor(
      1, static_cast<int64_t>(boxes.size()),
      [&](int64_t p) {
        // One voxel of background around the piece where the volume allows.
        const IndexBox box = grown[p] = boxes[p].grownBy({1, 1, 1}).clippedTo(g);
        VolumeGeometry cropped = g;
        cropped.size = box.extent();
        Volume<uint8_t> part(cropped, 0);
        std::vector<float> part_depth(static_cast<size_t>(cropped.voxelCount()), 0.0f);
        for (int64_t z = 0; z < cropped.size[2]; ++z)
          for (int64_t y = 0; y < cropped.size[1]; ++y)
            for (int64_t x = 0; x < cropped.size[0]; ++x) {
              const size_t v = static_cast<size_t>(g.offset(x + box.lo[0], y + box.lo[1], z + box.lo[2]));
              if (piece[v] != static_cast<uint32_t>(p)) continue;
              part.at(x, y, z) = 1;
              part_depth[static_cast<size_t>(cropped.offset(x, y, z))] = depth[v];
            }
        inner[static_cast<size_t>(p)] = structuresInBox(part, part_depth, options);
      },
      2);
  for (size_t p = 1; p < boxes.size(); ++p) {
    const IndexBox& box = grown[p];
    const VolumeGeometry& cropped = inner[p].ids.geometry;
    for (int64_t z = 0; z < cropped.size[2]; ++z)
      for (int64_t y = 0; y < cropped.size[1]; ++y)
        for (int64_t x = 0; x < cropped.size[0]; ++x)
          if (const uint32_t id = inner[p].ids.at(x, y, z))
            out.ids.at(x + box.lo[0], y + box.lo[1], z + box.lo[2]) = out.count + id;
    out.count += inner[p].count;
  }
  return out;
}

}  // namespace osteon::segmentation
