#include "mesh/MarchingCubes.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "common/Parallel.h"

namespace osteon::mesh {
namespace {

// Cube corners: c = x | y << 1 | z << 2. Edges 0–3 run along x, 4–7 along y,
// 8–11 along z.
constexpr int kEdgeCorners[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                     {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
// Faces, corners counter-clockwise seen from outside the cube.
constexpr int kFaceCorners[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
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
          entry.triangles.push_back(
              {loop[static_cast<size_t>(fan_start)], loop[(fan_start + i) % m], loop[(fan_start + i + 1) % m]});
      } else {
        const uint8_t centre = static_cast<uint8_t>(kCentre + entry.centre_loops.size());
        entry.centre_loops.push_back(loop);
        for (size_t i = 0; i < m; ++i) entry.triangles.push_back({centre, loop[i], loop[(i + 1) % m]});
      }
    }
  }
  return table;
}

// A case as the march reads it: fixed arrays instead of vectors.
struct Case {
  uint8_t edge_count = 0;  // the edges that carry a vertex, in the order the triangles meet them
  uint8_t edges[12] = {};
  uint8_t triangle_count = 0, loop_count = 0;
  uint8_t triangles[12][3] = {};  // at most 12: the loops share the cube's 12 edges
  uint8_t loop_size[4] = {};
  uint8_t loop_edges[4][12] = {};
};

std::array<Case, 256> buildCompactTable() {
  const std::array<CaseEntry, 256> entries = buildCaseTable();
  std::array<Case, 256> table{};
  for (size_t mask = 0; mask < 256; ++mask) {
    const CaseEntry& entry = entries[mask];
    Case& c = table[mask];
    c.triangle_count = static_cast<uint8_t>(entry.triangles.size());
    for (size_t t = 0; t < entry.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const uint8_t corner = c.triangles[t][k] = entry.triangles[t][static_cast<size_t>(k)];
        if (corner < kCentre && std::find(c.edges, c.edges + c.edge_count, corner) == c.edges + c.edge_count)
          c.edges[c.edge_count++] = corner;
      }
    c.loop_count = static_cast<uint8_t>(entry.centre_loops.size());
    for (size_t l = 0; l < entry.centre_loops.size(); ++l) {
      c.loop_size[l] = static_cast<uint8_t>(entry.centre_loops[l].size());
      std::copy(entry.centre_loops[l].begin(), entry.centre_loops[l].end(), c.loop_edges[l]);
    }
  }
  return table;
}

const std::array<Case, 256>& caseTable() {
  static const std::array<Case, 256> table = buildCompactTable();
  return table;
}

// Bits 0–3 of a corner column moved to cube corners 0, 2, 4, 6 (x = 0 side).
constexpr uint8_t kSpread[16] = {0, 1, 4, 5, 16, 17, 20, 21, 64, 65, 68, 69, 80, 81, 84, 85};

// Where each edge starts (its first corner's offset in the cube) and its axis.
struct EdgeStart {
  int dx, dy, dz, axis;
};
constexpr std::array<EdgeStart, 12> kEdgeStart = [] {
  std::array<EdgeStart, 12> starts{};
  for (int e = 0; e < 12; ++e) {
    const int c = kEdgeCorners[e][0];
    starts[static_cast<size_t>(e)] = {c & 1, (c >> 1) & 1, (c >> 2) & 1, e / 4};
  }
  return starts;
}();

// The field a march samples. A label's: inside where the voxel holds the value,
// every crossing half-way. The CT's: inside at or above iso, crossings
// interpolated, so it keeps the sample values too.
struct LabelField {
  static constexpr bool kInterpolates = false;
  const uint8_t* voxels;
  uint8_t value;
  void inside(uint8_t* out, int64_t offset, int64_t n) const {
    const uint8_t* row = voxels + offset;
    for (int64_t x = 0; x < n; ++x) out[x] = row[x] == value;
  }
  void values(float*, int64_t, int64_t) const {}
};

struct CtField {
  static constexpr bool kInterpolates = true;
  const int16_t* voxels;
  float iso;
  void inside(uint8_t* out, int64_t offset, int64_t n) const {
    const int16_t* row = voxels + offset;
    for (int64_t x = 0; x < n; ++x) out[x] = static_cast<float>(row[x]) >= iso;
  }
  void values(float* out, int64_t offset, int64_t n) const {
    const int16_t* row = voxels + offset;
    for (int64_t x = 0; x < n; ++x) out[x] = row[x];
  }
};

// One layer of corner samples (z fixed): inside flags and, for an interpolating
// field, the values. Beyond the volume (only the one-voxel margin) is outside.
struct Layer {
  std::vector<uint8_t> inside;
  std::vector<float> values;
};

// Marches the cubes whose corners span voxels lo - 1 … hi + 1.
template <class Field>
TriangleMesh march(const VolumeGeometry& g, Index3 lo, Index3 hi, const Field& field) {
  const Case* table = caseTable().data();
  const int64_t x0 = lo[0] - 1, y0 = lo[1] - 1, z0 = lo[2] - 1;
  const int64_t nx = hi[0] - lo[0] + 3, ny = hi[1] - lo[1] + 3, nz = hi[2] - lo[2] + 3;  // corner points
  const size_t plane = static_cast<size_t>(nx * ny);
  auto fillLayer = [&](Layer& layer, int64_t z) {
    std::fill(layer.inside.begin(), layer.inside.end(), uint8_t{0});
    // Where a crossing meets the margin, the margin's value is just outside.
    if constexpr (Field::kInterpolates) std::fill(layer.values.begin(), layer.values.end(), field.iso - 1.0f);
    if (z < 0 || z >= g.size[2]) return;
    const int64_t first = std::max<int64_t>(0, -x0), last = std::min<int64_t>(nx - 1, g.size[0] - 1 - x0);
    for (int64_t y = 0; y < ny; ++y) {
      const int64_t j = y0 + y;
      if (j < 0 || j >= g.size[1]) continue;
      const size_t at = static_cast<size_t>(y * nx + first);
      const int64_t offset = g.offset(x0 + first, j, z);
      field.inside(&layer.inside[at], offset, last - first + 1);
      if constexpr (Field::kInterpolates) field.values(&layer.values[at], offset, last - first + 1);
    }
  };
  Layer below, above;
  for (Layer* layer : {&below, &above}) {
    layer->inside.assign(plane, 0);
    if constexpr (Field::kInterpolates) layer->values.assign(plane, 0.0f);
  }
  // Vertex ids + 1 of edge crossings: x- and y-edges of the lower and upper corner
  // layers, z-edges between them. Ids only grow, so a slot holds a vertex of this
  // layer's cubes (the upper and middle ones) or the last's (the lower ones) when
  // it is at least the vertex count those started with, + 1: nothing is cleared
  // between layers, and 0 is never one.
  std::vector<uint32_t> x_low(plane, 0), x_high(plane, 0), y_low(plane, 0), y_high(plane, 0), z_mid(plane, 0);
  uint32_t last_layer_start = 1;

  // The table's loops run clockwise seen from outside in index space; a
  // direction matrix that mirrors (determinant < 0) turns them the other way.
  const Mat3& d = g.direction;
  const double det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
                     d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                     d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
  const int second = det < 0 ? 1 : 2, third = det < 0 ? 2 : 1;
  TriangleMesh mesh;
  // Room for what a bone usually gives, so that the arrays do not grow (and copy)
  // as they fill: about 2 triangles per voxel face on its surface, which for the
  // phantom's bones is 0.7–0.8 of its box's faces. Room not used costs no memory.
  const size_t box_faces = static_cast<size_t>(2 * (nx * ny + ny * nz + nx * nz));
  mesh.indices.reserve(3 * 2 * box_faces);
  mesh.positions.reserve(box_faces);
  std::vector<uint8_t> column(static_cast<size_t>(nx) + 8, 0);
  fillLayer(below, z0);
  for (int64_t z = 0; z + 1 < nz; ++z) {
    fillLayer(above, z0 + z + 1);
    const uint32_t layer_start = static_cast<uint32_t>(mesh.positions.size()) + 1;
    uint32_t* slots[12];
    uint32_t valid_from[12];
    const Layer* layers[2] = {&below, &above};
    for (int e = 0; e < 12; ++e) {
      const EdgeStart& s = kEdgeStart[static_cast<size_t>(e)];
      std::vector<uint32_t>& ids = s.axis == 2   ? z_mid
                                   : s.axis == 0 ? (s.dz ? x_high : x_low)
                                                 : (s.dz ? y_high : y_low);
      slots[e] = ids.data() + s.dy * nx + s.dx;
      valid_from[e] = s.axis != 2 && s.dz == 0 ? last_layer_start : layer_start;
    }
    for (int64_t y = 0; y + 1 < ny; ++y) {
      const size_t row = static_cast<size_t>(y * nx);
      const uint8_t* b0 = &below.inside[row];
      const uint8_t* b1 = b0 + nx;
      const uint8_t* a0 = &above.inside[row];
      const uint8_t* a1 = a0 + nx;
      // Per corner column x, which of its four samples are inside: bit 0 b0, 1 b1,
      // 2 a0, 3 a1. A cube's case is two neighbouring columns interleaved.
      uint8_t* col = column.data();
      for (int64_t x = 0; x < nx; ++x) col[x] = static_cast<uint8_t>(b0[x] | b1[x] << 1 | a0[x] << 2 | a1[x] << 3);
      for (int64_t x = 0; x + 1 < nx; ++x) {
        // Eight cubes at once where nine columns are all outside or all inside
        // (the padding past nx is outside, which only stops a skip early).
        if (x + 9 <= nx) {
          uint64_t word;
          std::memcpy(&word, col + x, sizeof word);
          if ((word == 0 && col[x + 8] == 0) || (word == 0x0F0F0F0F0F0F0F0Full && col[x + 8] == 15)) {
            x += 7;
            continue;
          }
        }
        const uint8_t left = col[x], right = col[x + 1];
        if ((left | right) == 0 || (left & right) == 15) continue;
        const Case& c = table[kSpread[left] | kSpread[right] << 1];
        const size_t cube = row + static_cast<size_t>(x);
        uint32_t ids[12 + 4];
        for (int n = 0; n < c.edge_count; ++n) {
          const int e = c.edges[n];
          uint32_t& slot = slots[e][cube];
          if (slot < valid_from[e]) {
            const EdgeStart& s = kEdgeStart[static_cast<size_t>(e)];
            double t = 0.5;
            if constexpr (Field::kInterpolates) {
              const size_t at = cube + static_cast<size_t>(s.dy * nx + s.dx);
              const float* first = layers[s.dz]->values.data() + at;
              const float va = *first;
              const float vb = s.axis == 0 ? first[1] : s.axis == 1 ? first[nx] : above.values[at];
              t = va == vb ? 0.5 : (field.iso - va) / static_cast<double>(vb - va);
            }
            double p[3] = {static_cast<double>(x0 + x + s.dx), static_cast<double>(y0 + y + s.dy),
                           static_cast<double>(z0 + z + s.dz)};
            p[s.axis] += t;
            const Vec3 q = g.indexToLps({p[0], p[1], p[2]});
            mesh.positions.push_back({static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2])});
            slot = static_cast<uint32_t>(mesh.positions.size());
          }
          ids[e] = slot - 1;
        }
        for (int l = 0; l < c.loop_count; ++l) {
          float sum[3] = {0, 0, 0};
          for (int i = 0; i < c.loop_size[l]; ++i)
            for (int a = 0; a < 3; ++a) sum[a] += mesh.positions[ids[c.loop_edges[l][i]]][static_cast<size_t>(a)];
          const float n = c.loop_size[l];
          ids[kCentre + l] = static_cast<uint32_t>(mesh.positions.size());
          mesh.positions.push_back({sum[0] / n, sum[1] / n, sum[2] / n});
        }
        for (int t = 0; t < c.triangle_count; ++t) {
          mesh.indices.push_back(ids[c.triangles[t][0]]);
          mesh.indices.push_back(ids[c.triangles[t][second]]);
          mesh.indices.push_back(ids[c.triangles[t][third]]);
        }
      }
    }
    std::swap(below, above);
    x_low.swap(x_high);
    y_low.swap(y_high);
    last_layer_start = layer_start;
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
        // Per row, each value's first and last column, then its box once: the
        // values met in this row are those whose stamp is the row's.
        int64_t first[256], last[256];
        int64_t stamp[256];
        std::fill(std::begin(stamp), std::end(stamp), -1);
        uint8_t met[256];
        for (int64_t j = 0; j < g.size[1]; ++j) {
          const uint8_t* row = &labels.voxels[static_cast<size_t>(g.offset(0, j, k))];
          int met_count = 0;
          for (int64_t i = 0; i < g.size[0]; ++i) {
            if (i + 32 <= g.size[0]) {  // background skipped 32, then 8 voxels at a time
              uint64_t w[4];
              std::memcpy(w, row + i, sizeof w);
              if ((w[0] | w[1] | w[2] | w[3]) == 0) {
                i += 31;
                continue;
              }
            }
            if (i + 8 <= g.size[0]) {
              uint64_t word;
              std::memcpy(&word, row + i, sizeof word);
              if (word == 0) {
                i += 7;
                continue;
              }
            }
            const uint8_t v = row[i];
            if (v == 0) continue;
            if (stamp[v] != j) stamp[v] = j, first[v] = i, met[met_count++] = v;
            last[v] = i;
          }
          for (int m = 0; m < met_count; ++m) {
            LabelBox& b = boxes[met[m]];
            b.lo = {std::min(b.lo[0], first[met[m]]), std::min(b.lo[1], j), k};
            b.hi = {std::max(b.hi[0], last[met[m]]), std::max(b.hi[1], j), k};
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
    mesh = march(labels.geometry, box.lo, box.hi, LabelField{labels.voxels.data(), info.value});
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
  parallelFor(
      0, static_cast<int64_t>(meshes.size()),
      [&](int64_t n) {
        const LabelInfo& info = labels[static_cast<size_t>(n)];
        meshes[static_cast<size_t>(n)] = meshInBox(image, info, boxes[info.value]);
      },
      threads);
  return meshes;
}

std::vector<TriangleMesh> meshLabels(const LabelledVolume& labels, unsigned threads) {
  return meshLabels(labels.image, labels.table.labels, threads);
}

TriangleMesh isosurface(const CtVolume& ct, float iso_hu) {
  const Index3& n = ct.geometry.size;
  TriangleMesh mesh = march(ct.geometry, {0, 0, 0}, {n[0] - 1, n[1] - 1, n[2] - 1}, CtField{ct.voxels.data(), iso_hu});
  mesh.name = "isosurface";
  return mesh;
}

}  // namespace osteon::mesh
