#include "segmentation/FilledBoneMask.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/FaceNeighbours.h"
#include "common/Parallel.h"
#include "segmentation/GreyMorphology.h"
#include "segmentation/SliceOutside.h"

namespace osteon::segmentation {
namespace {

// Pixels not in `wall` that the slice's border cannot reach (SliceOutside.h).
std::vector<uint8_t> enclosedBy(const std::vector<uint8_t>& wall, int64_t w, int64_t h) {
  std::vector<uint8_t> outside;
  markOutside(
      w, h, [&](int64_t p) { return wall[static_cast<size_t>(p)] != 0; }, outside);
  std::vector<uint8_t> enclosed(wall.size(), 0);
  for (size_t p = 0; p < wall.size(); ++p) enclosed[p] = !wall[p] && !outside[p];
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

// Background the bone encloses in 3D: what cannot reach the volume's border
// through face-connected non-bone voxels.
int64_t fillCavities(Volume<uint8_t>& bone) {
  const VolumeGeometry& g = bone.geometry;
  std::vector<uint8_t> reached(bone.voxels.size(), 0);
  std::vector<int64_t> stack;
  auto push = [&](int64_t v) {
    if (!bone.voxels[static_cast<size_t>(v)] && !reached[static_cast<size_t>(v)])
      reached[static_cast<size_t>(v)] = 1, stack.push_back(v);
  };
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x)
        if (x == 0 || y == 0 || z == 0 || x + 1 == g.size[0] || y + 1 == g.size[1] || z + 1 == g.size[2])
          push(g.offset(x, y, z));
  while (!stack.empty()) {
    const int64_t v = stack.back();
    stack.pop_back();
    forEachFaceNeighbour(g, v, [&](int64_t n, int) { push(n); });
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
  Volume<uint8_t> coronal(g, 0), sagittal(g, 0);
  fillHolesAcross(bone, 1, coronal);
  fillHolesAcross(bone, 0, sagittal);
  for (size_t v = 0; v < bone.voxels.size(); ++v)
    if (coronal.voxels[v] && sagittal.voxels[v]) bone.voxels[v] = 1;
  fillCavities(bone);
  if (allowed)
    for (size_t v = 0; v < bone.voxels.size(); ++v) bone.voxels[v] &= allowed->voxels[v] ? 1 : 0;
  out.inside = std::move(bone);
  out.filled = std::count(out.inside.voxels.begin(), out.inside.voxels.end(), uint8_t{1}) - out.above_threshold;
  return out;
}

}  // namespace osteon::segmentation
