#include "mesh/MarchingCubes.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

#include "common/Parallel.h"

namespace osteon::mesh {
namespace {

// Cube corners: c = x | y << 1 | z << 2. Edges 0–3 run along x, 4–7 along y,
// 8–11 along z.
constexpr int kEdgeCorners[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                     {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
// Faces, corners counter-clockwise seen from outside the cube.
constexpr int kFaceCorners[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                    {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
constexpr int kCentre = 12;  // a triangle corner >= kCentre names the centre of loop (ref - kCentre)

int edgeBetween(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) || (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
      return e;
  return -1;
}

bool edgesShareAFace(int e1, int e2) {
  for (const auto& face : kFaceCorners) {
    int found = 0;
    for (int i = 0; i < 4; ++i) {
      const int e = edgeBetween(face[i], face[(i + 1) % 4]);
      found += (e == e1) + (e == e2);
    }
    if (found == 2) return true;
  }
  return false;
}

struct CaseEntry {
  std::vector<std::array<uint8_t, 3>> triangles;   // corners: edge ids, or kCentre + loop
  std::vector<std::vector<uint8_t>> centre_loops;  // edges averaged for each centre vertex
};

std::array<CaseEntry, 256> buildCaseTable() {
  std::array<CaseEntry, 256> table;
  for (int mask = 0; mask < 256; ++mask) {
    auto in = [mask](int c) { return (mask >> c) & 1; };
    // On each face, a segment from every edge where the walk leaves the inside to
    // the next edge where it enters again: outside corners are cut off, inside
    // corners stay joined.
    int next[12];
    std::fill(std::begin(next), std::end(next), -1);
    for (const auto& face : kFaceCorners)
      for (int i = 0; i < 4; ++i) {
        if (!(in(face[i]) && !in(face[(i + 1) % 4]))) continue;
        for (int j = 1; j <= 4; ++j) {
          const int a = face[(i + j) % 4], b = face[(i + j + 1) % 4];
          if (!in(a) && in(b)) {
            next[edgeBetween(face[i], face[(i + 1) % 4])] = edgeBetween(a, b);
            break;
          }
        }
      }
    bool used[12] = {};
    CaseEntry& entry = table[static_cast<size_t>(mask)];
    for (int start = 0; start < 12; ++start) {
      if (next[start] < 0 || used[start]) continue;
      std::vector<uint8_t> loop;
      for (int e = start; !used[e]; e = next[e]) {
        used[e] = true;
        loop.push_back(static_cast<uint8_t>(e));
      }
      const size_t m = loop.size();
      // A fan from a vertex none of whose diagonals joins two edges of one face: such
      // a diagonal could also be a neighbouring cube's and make an edge of 4 triangles.
      int fan_start = -1;
      for (size_t s = 0; s < m && fan_start < 0; ++s) {
        bool safe = true;
        for (size_t i = 2; i + 1 < m && safe; ++i) safe = !edgesShareAFace(loop[s], loop[(s + i) % m]);
        if (safe) fan_start = static_cast<int>(s);
      }
      if (fan_start >= 0) {
        for (size_t i = 1; i + 1 < m; ++i)
          entry.triangles.push_back({loop[static_cast<size_t>(fan_start)], loop[(fan_start + i) % m],
                                     loop[(fan_start + i + 1) % m]});
      } else {
        const uint8_t centre = static_cast<uint8_t>(kCentre + entry.centre_loops.size());
        entry.centre_loops.push_back(loop);
        for (size_t i = 0; i < m; ++i) entry.triangles.push_back({centre, loop[i], loop[(i + 1) % m]});
      }
    }
  }
  return table;
}

const std::array<CaseEntry, 256>& caseTable() {
  static const std::array<CaseEntry, 256> table = buildCaseTable();
  return table;
}

constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();

// Bits 0–3 of a corner column moved to cube corners 0, 2, 4, 6 (x = 0 side).
constexpr uint8_t kSpread[16] = {0, 1, 4, 5, 16, 17, 20, 21, 64, 65, 68, 69, 80, 81, 84, 85};

// Marches the cubes whose corners span voxels lo - 1 … hi + 1; samples beyond
// the volume are outside. sampleRow(out, i, j, k, n) writes the field at voxels
// (i … i + n − 1, j, k), all inside the volume; inside means >= iso.
template <class SampleRow>
TriangleMesh march(const VolumeGeometry& g, Index3 lo, Index3 hi, float iso, SampleRow&& sampleRow) {
  const CaseEntry* table = caseTable().data();
  const int64_t x0 = lo[0] - 1, y0 = lo[1] - 1, z0 = lo[2] - 1;
  const int64_t nx = hi[0] - lo[0] + 3, ny = hi[1] - lo[1] + 3, nz = hi[2] - lo[2] + 3;  // corner points
  const float outside = iso - 1.0f;
  // One layer of corner samples; only the one-voxel margin can lie beyond the volume.
  auto fillLayer = [&](std::vector<float>& layer, int64_t z) {
    const bool z_inside = z >= 0 && z < g.size[2];
    for (int64_t y = 0; y < ny; ++y) {
      float* row = &layer[static_cast<size_t>(y * nx)];
      const int64_t j = y0 + y;
      if (!z_inside || j < 0 || j >= g.size[1]) {
        std::fill(row, row + nx, outside);
        continue;
      }
      const int64_t first = std::max<int64_t>(0, -x0), last = std::min<int64_t>(nx - 1, g.size[0] - 1 - x0);
      std::fill(row, row + first, outside);
      sampleRow(row + first, x0 + first, j, z, last - first + 1);
      std::fill(row + last + 1, row + nx, outside);
    }
  };
  std::vector<float> below(static_cast<size_t>(nx * ny)), above(below.size());
  // Vertex ids of edge crossings: x- and y-edges of the lower and upper corner
  // layers, z-edges between them.
  const size_t plane = static_cast<size_t>(nx * ny);
  std::vector<uint32_t> x_low(plane, kNoVertex), x_high(plane, kNoVertex), y_low(plane, kNoVertex),
      y_high(plane, kNoVertex), z_mid(plane, kNoVertex);

  // The table's loops run clockwise seen from outside in index space; a
  // direction matrix that mirrors (determinant < 0) turns them the other way.
  const Mat3& d = g.direction;
  const double det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                     d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
  const bool flip = det < 0;
  TriangleMesh mesh;
  auto addVertex = [&](double ix, double iy, double iz) {
    const Vec3 p = g.indexToLps({ix, iy, iz});
    mesh.positions.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
    return static_cast<uint32_t>(mesh.positions.size() - 1);
  };
  // Where the field crosses iso between two corner samples, 0..1 from the first.
  auto crossing = [iso](float a, float b) { return a == b ? 0.5 : (iso - a) / static_cast<double>(b - a); };

  std::vector<uint8_t> column(static_cast<size_t>(nx));
  fillLayer(below, z0);
  for (int64_t z = 0; z + 1 < nz; ++z) {
    fillLayer(above, z0 + z + 1);
    std::fill(z_mid.begin(), z_mid.end(), kNoVertex);
    std::fill(x_high.begin(), x_high.end(), kNoVertex);
    std::fill(y_high.begin(), y_high.end(), kNoVertex);
    for (int64_t y = 0; y + 1 < ny; ++y) {
      const float* b0 = &below[static_cast<size_t>(y * nx)];
      const float* b1 = b0 + nx;
      const float* a0 = &above[static_cast<size_t>(y * nx)];
      const float* a1 = a0 + nx;
      // Per corner column x, which of its four samples are inside: bit 0 b0, 1 b1,
      // 2 a0, 3 a1. A cube's case is two neighbouring columns interleaved.
      for (int64_t x = 0; x < nx; ++x)
        column[static_cast<size_t>(x)] = static_cast<uint8_t>((b0[x] >= iso) | (b1[x] >= iso) << 1 |
                                                              (a0[x] >= iso) << 2 | (a1[x] >= iso) << 3);
      for (int64_t x = 0; x + 1 < nx; ++x) {
        const uint8_t left = column[static_cast<size_t>(x)], right = column[static_cast<size_t>(x) + 1];
        if ((left | right) == 0 || (left & right) == 15) continue;
        const int mask = kSpread[left] | kSpread[right] << 1;
        const float v[8] = {b0[x], b0[x + 1], b1[x], b1[x + 1], a0[x], a0[x + 1], a1[x], a1[x + 1]};
        const CaseEntry& entry = table[mask];
        uint32_t ids[12 + 4];
        auto edgeVertex = [&](int e) -> uint32_t {
          const int ca = kEdgeCorners[e][0], cb = kEdgeCorners[e][1];
          const int64_t cx = x + (ca & 1), cy = y + ((ca >> 1) & 1), cz = (ca >> 2) & 1;
          uint32_t* slot;
          if (e < 4) slot = &(cz ? x_high : x_low)[static_cast<size_t>(cy * nx + cx)];
          else if (e < 8) slot = &(cz ? y_high : y_low)[static_cast<size_t>(cy * nx + cx)];
          else slot = &z_mid[static_cast<size_t>(cy * nx + cx)];
          if (*slot == kNoVertex) {
            const double t = crossing(v[ca], v[cb]);
            const int axis = e < 4 ? 0 : e < 8 ? 1 : 2;
            double p[3] = {static_cast<double>(x0 + cx), static_cast<double>(y0 + cy), static_cast<double>(z0 + z + cz)};
            p[axis] += t;
            *slot = addVertex(p[0], p[1], p[2]);
          }
          return *slot;
        };
        for (const auto& tri : entry.triangles)
          for (uint8_t corner : tri)
            if (corner < kCentre) ids[corner] = edgeVertex(corner);
        for (size_t l = 0; l < entry.centre_loops.size(); ++l) {
          float sum[3] = {0, 0, 0};
          for (uint8_t e : entry.centre_loops[l])
            for (int a = 0; a < 3; ++a) sum[a] += mesh.positions[ids[e]][a];
          const float n = static_cast<float>(entry.centre_loops[l].size());
          mesh.positions.push_back({sum[0] / n, sum[1] / n, sum[2] / n});
          ids[kCentre + l] = static_cast<uint32_t>(mesh.positions.size() - 1);
        }
        for (const auto& tri : entry.triangles) {
          mesh.indices.push_back(ids[tri[0]]);
          mesh.indices.push_back(ids[tri[flip ? 1 : 2]]);
          mesh.indices.push_back(ids[tri[flip ? 2 : 1]]);
        }
      }
    }
    below.swap(above);
    x_low.swap(x_high);
    y_low.swap(y_high);
  }
  return mesh;
}

}  // namespace

std::vector<LabelBox> labelBoxes(const LabelImage& labels, unsigned threads) {
  const VolumeGeometry& g = labels.geometry;
  const LabelBox none{{g.size[0], g.size[1], g.size[2]}, {-1, -1, -1}};
  std::vector<std::vector<LabelBox>> per_slice(static_cast<size_t>(g.size[2]));
  parallelFor(
      0, g.size[2],
      [&](int64_t k) {
        std::vector<LabelBox>& boxes = per_slice[static_cast<size_t>(k)];
        boxes.assign(256, none);
        for (int64_t j = 0; j < g.size[1]; ++j) {
          const uint8_t* row = &labels.voxels[static_cast<size_t>(g.offset(0, j, k))];
          for (int64_t i = 0; i < g.size[0]; ++i) {
            if (i + 8 <= g.size[0]) {
              uint64_t word;
              std::memcpy(&word, row + i, sizeof word);
              if (word == 0) {
                i += 7;
                continue;
              }
            }
            if (row[i] == 0) continue;
            LabelBox& b = boxes[row[i]];
            b.lo = {std::min(b.lo[0], i), std::min(b.lo[1], j), k};
            b.hi = {std::max(b.hi[0], i), std::max(b.hi[1], j), k};
          }
        }
      },
      threads);
  std::vector<LabelBox> boxes(256, none);
  for (const std::vector<LabelBox>& slice : per_slice)
    for (size_t v = 0; v < 256; ++v) {
      if (slice[v].empty()) continue;
      for (int a = 0; a < 3; ++a) {
        boxes[v].lo[a] = std::min(boxes[v].lo[a], slice[v].lo[a]);
        boxes[v].hi[a] = std::max(boxes[v].hi[a], slice[v].hi[a]);
      }
    }
  return boxes;
}

namespace {

TriangleMesh meshInBox(const LabelImage& labels, const LabelInfo& info, const LabelBox& box) {
  TriangleMesh mesh;
  if (!box.empty()) {
    const VolumeGeometry& g = labels.geometry;
    const uint8_t* voxels = labels.voxels.data();
    const uint8_t value = info.value;
    mesh = march(g, box.lo, box.hi, 0.5f, [&](float* out, int64_t i, int64_t j, int64_t k, int64_t n) {
      const uint8_t* row = voxels + g.offset(i, j, k);
      for (int64_t x = 0; x < n; ++x) out[x] = row[x] == value ? 1.0f : 0.0f;
    });
  }
  mesh.name = info.name;
  mesh.color = info.color;
  return mesh;
}

}  // namespace

TriangleMesh meshLabel(const LabelImage& labels, const LabelInfo& info) {
  return meshInBox(labels, info, labelBoxes(labels)[info.value]);
}

std::vector<TriangleMesh> meshLabels(const LabelImage& image, const std::vector<LabelInfo>& labels, unsigned threads) {
  return meshLabels(image, labels, labelBoxes(image, threads), threads);
}

std::vector<TriangleMesh> meshLabels(const LabelImage& image, const std::vector<LabelInfo>& labels,
                                     const std::vector<LabelBox>& boxes, unsigned threads) {
  std::vector<TriangleMesh> meshes(labels.size());
  parallelFor(0, static_cast<int64_t>(meshes.size()), [&](int64_t n) {
    const LabelInfo& info = labels[static_cast<size_t>(n)];
    meshes[static_cast<size_t>(n)] = meshInBox(image, info, boxes[info.value]);
  }, threads);
  return meshes;
}

std::vector<TriangleMesh> meshLabels(const LabelledVolume& labels, unsigned threads) {
  return meshLabels(labels.image, labels.table.labels, threads);
}

TriangleMesh isosurface(const CtVolume& ct, float iso_hu) {
  const VolumeGeometry& g = ct.geometry;
  const int16_t* voxels = ct.voxels.data();
  TriangleMesh mesh = march(g, {0, 0, 0}, {g.size[0] - 1, g.size[1] - 1, g.size[2] - 1}, iso_hu,
                            [&](float* out, int64_t i, int64_t j, int64_t k, int64_t n) {
                              const int16_t* row = voxels + g.offset(i, j, k);
                              for (int64_t x = 0; x < n; ++x) out[x] = row[x];
                            });
  mesh.name = "isosurface";
  return mesh;
}

}  // namespace osteon::mesh
