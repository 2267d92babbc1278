#include "segmentation/FilledBoneMask.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/Parallel.h"
#include "segmentation/GreyMorphology.h"

namespace osteon::segmentation {
namespace {

// One plane of the volume (axis = the one held fixed), u fastest.
struct Plane {
  int axis = 2;
  int64_t u_size = 0, v_size = 0;
  int64_t u_stride = 0, v_stride = 0;  // voxel offsets per step along u and v
  int64_t start = 0;                   // offset of (0, 0)
  int64_t offset(int64_t u, int64_t v) const { return start + u * u_stride + v * v_stride; }
};

Plane planeOf(const VolumeGeometry& g, int axis, int64_t index) {
  const int64_t stride[3] = {1, g.size[0], g.size[0] * g.size[1]};
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
  return {axis, g.size[u], g.size[v], stride[u], stride[v], index * stride[axis]};
}

// Pixels not in `wall` that cannot reach the plane's border through 4-connected
// pixels not in `wall`.
std::vector<uint8_t> enclosedBy(const std::vector<uint8_t>& wall, int64_t w, int64_t h) {
  std::vector<uint8_t> reached(wall.size(), 0);
  std::vector<int64_t> stack;
  auto push = [&](int64_t p) {
    if (!wall[static_cast<size_t>(p)] && !reached[static_cast<size_t>(p)]) reached[static_cast<size_t>(p)] = 1, stack.push_back(p);
  };
  for (int64_t x = 0; x < w; ++x) push(x), push((h - 1) * w + x);
  for (int64_t y = 0; y < h; ++y) push(y * w), push(y * w + w - 1);
  while (!stack.empty()) {
    const int64_t p = stack.back();
    stack.pop_back();
    const int64_t x = p % w, y = p / w;
    if (x > 0) push(p - 1);
    if (x + 1 < w) push(p + 1);
    if (y > 0) push(p - w);
    if (y + 1 < h) push(p + w);
  }
  std::vector<uint8_t> enclosed(wall.size(), 0);
  for (size_t p = 0; p < wall.size(); ++p) enclosed[p] = !wall[p] && !reached[p];
  return enclosed;
}

// Holes of `bone` in one axial slice: those its pixels enclose, and those a
// closing over ±close_px encloses whose median HU is at least min_hole_hu.
std::vector<uint8_t> axialHoles(const std::vector<uint8_t>& bone, const int16_t* hu, int64_t w, int64_t h,
                                const Index3& close_px, int min_hole_hu) {
  std::vector<uint8_t> holes = enclosedBy(bone, w, h);
  if (close_px[0] <= 0 && close_px[1] <= 0) return holes;
  std::vector<int> closed(bone.begin(), bone.end());
  greyClosing(closed, {w, h, 1}, close_px);
  std::vector<uint8_t> wall(closed.begin(), closed.end());
  std::vector<uint8_t> enclosed = enclosedBy(wall, w, h);
  // Each hole of the closed slice, 4-connected, judged by its median HU.
  std::vector<uint8_t> seen(bone.size(), 0);
  std::vector<int64_t> piece, stack;
  std::vector<int> values;
  for (int64_t start = 0; start < w * h; ++start) {
    if (!enclosed[static_cast<size_t>(start)] || seen[static_cast<size_t>(start)]) continue;
    piece.clear();
    values.clear();
    stack.assign(1, start);
    seen[static_cast<size_t>(start)] = 1;
    while (!stack.empty()) {
      const int64_t p = stack.back();
      stack.pop_back();
      piece.push_back(p);
      values.push_back(hu[p]);
      const int64_t x = p % w, y = p / w;
      for (int64_t q : {x > 0 ? p - 1 : -1, x + 1 < w ? p + 1 : -1, y > 0 ? p - w : -1, y + 1 < h ? p + w : -1})
        if (q >= 0 && enclosed[static_cast<size_t>(q)] && !seen[static_cast<size_t>(q)])
          seen[static_cast<size_t>(q)] = 1, stack.push_back(q);
    }
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    if (values[values.size() / 2] < min_hole_hu) continue;
    for (int64_t p : piece) holes[static_cast<size_t>(p)] = 1;
  }
  return holes;
}

// Voxels of no bone that `bone` encloses within their plane across `axis`.
std::vector<uint8_t> enclosedAcross(const Volume<uint8_t>& bone, int axis) {
  const VolumeGeometry& g = bone.geometry;
  std::vector<uint8_t> out(bone.voxels.size(), 0);
  parallelFor(0, g.size[axis], [&](int64_t index) {
    const Plane plane = planeOf(g, axis, index);
    std::vector<uint8_t> wall(static_cast<size_t>(plane.u_size * plane.v_size));
    for (int64_t v = 0; v < plane.v_size; ++v)
      for (int64_t u = 0; u < plane.u_size; ++u)
        wall[static_cast<size_t>(v * plane.u_size + u)] = bone.voxels[static_cast<size_t>(plane.offset(u, v))];
    const std::vector<uint8_t> enclosed = enclosedBy(wall, plane.u_size, plane.v_size);
    for (int64_t v = 0; v < plane.v_size; ++v)
      for (int64_t u = 0; u < plane.u_size; ++u)
        if (enclosed[static_cast<size_t>(v * plane.u_size + u)]) out[static_cast<size_t>(plane.offset(u, v))] = 1;
  });
  return out;
}

// Background the bone encloses in 3D: what cannot reach the volume's border
// through face-connected non-bone voxels.
int64_t fillCavities(Volume<uint8_t>& bone) {
  const VolumeGeometry& g = bone.geometry;
  std::vector<uint8_t> reached(bone.voxels.size(), 0);
  std::vector<int64_t> stack;
  auto push = [&](int64_t v) {
    if (!bone.voxels[static_cast<size_t>(v)] && !reached[static_cast<size_t>(v)]) reached[static_cast<size_t>(v)] = 1, stack.push_back(v);
  };
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x)
        if (x == 0 || y == 0 || z == 0 || x + 1 == g.size[0] || y + 1 == g.size[1] || z + 1 == g.size[2])
          push(g.offset(x, y, z));
  const int64_t stride[3] = {1, g.size[0], g.size[0] * g.size[1]};
  while (!stack.empty()) {
    const int64_t v = stack.back();
    stack.pop_back();
    const Index3 at = g.indexOf(v);
    for (int a = 0; a < 3; ++a) {
      if (at[a] > 0) push(v - stride[a]);
      if (at[a] + 1 < g.size[a]) push(v + stride[a]);
    }
  }
  int64_t filled = 0;
  for (size_t v = 0; v < bone.voxels.size(); ++v)
    if (!bone.voxels[v] && !reached[v]) bone.voxels[v] = 1, ++filled;
  return filled;
}

}  // namespace

FilledMask filledBoneMask(const CtVolume& smoothed, const Volume<uint8_t>* allowed, const FilledMaskOptions& options) {
  const VolumeGeometry& g = smoothed.geometry;
  FilledMask out;
  out.inside = Volume<uint8_t>(g, 0);
  for (size_t v = 0; v < smoothed.voxels.size(); ++v)
    if (smoothed.voxels[v] >= options.threshold_hu && (!allowed || allowed->voxels[v])) out.inside.voxels[v] = 1;
  out.above_threshold = std::count(out.inside.voxels.begin(), out.inside.voxels.end(), uint8_t{1});

  const Index3 close_px{static_cast<int64_t>(std::lround(options.close_gaps_mm / g.spacing_mm[0])),
                        static_cast<int64_t>(std::lround(options.close_gaps_mm / g.spacing_mm[1])), 0};
  const int64_t w = g.size[0], h = g.size[1];
  Volume<uint8_t> bone = out.inside;
  parallelFor(0, g.size[2], [&](int64_t k) {
    const size_t first = static_cast<size_t>(k * w * h);
    const std::vector<uint8_t> slice(out.inside.voxels.begin() + first, out.inside.voxels.begin() + first + w * h);
    const std::vector<uint8_t> holes =
        axialHoles(slice, smoothed.voxels.data() + first, w, h, close_px, options.min_hole_hu);
    for (size_t p = 0; p < holes.size(); ++p)
      if (holes[p]) bone.voxels[first + p] = 1;
  });
  const std::vector<uint8_t> coronal = enclosedAcross(bone, 1), sagittal = enclosedAcross(bone, 0);
  for (size_t v = 0; v < bone.voxels.size(); ++v)
    if (coronal[v] && sagittal[v]) bone.voxels[v] = 1;
  fillCavities(bone);
  if (allowed)
    for (size_t v = 0; v < bone.voxels.size(); ++v) bone.voxels[v] &= allowed->voxels[v] ? 1 : 0;
  out.inside = std::move(bone);
  out.filled = std::count(out.inside.voxels.begin(), out.inside.voxels.end(), uint8_t{1}) - out.above_threshold;
  return out;
}

}  // namespace osteon::segmentation
