#include "osgkit/SliceImages.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace osteon::osgkit {
namespace {

uint8_t grey(int16_t hu, const WindowLevel& w) {
  const double t = (hu - (w.level - w.window / 2)) / w.window;
  return static_cast<uint8_t>(std::lround(255 * std::clamp(t, 0.0, 1.0)));
}

uint8_t mix(uint8_t under, double over, double opacity) {
  return static_cast<uint8_t>(std::lround((1 - opacity) * under + opacity * 255 * over));
}

}  // namespace

int acrossAxis(SliceAxis axis) { return axis == SliceAxis::Axial ? 2 : axis == SliceAxis::Coronal ? 1 : 0; }

std::pair<int64_t, int64_t> sliceSize(const VolumeGeometry& g, SliceAxis axis) {
  switch (axis) {
    case SliceAxis::Axial:
      return {g.size[0], g.size[1]};
    case SliceAxis::Coronal:
      return {g.size[0], g.size[2]};
    case SliceAxis::Sagittal:
      return {g.size[1], g.size[2]};
  }
  return {0, 0};
}

Index3 voxelAtPixel(const VolumeGeometry& g, const SliceView& view, int64_t column, int64_t row) {
  switch (view.axis) {
    case SliceAxis::Axial:
      return {column, row, view.index};  // right = +i (left), down = +j (posterior)
    case SliceAxis::Coronal:
      return {column, view.index, g.size[2] - 1 - row};  // up = +k (superior)
    case SliceAxis::Sagittal:
      return {view.index, column, g.size[2] - 1 - row};  // right = +j (posterior)
  }
  return {0, 0, 0};
}

std::pair<int64_t, int64_t> pixelOfVoxel(const VolumeGeometry& g, SliceAxis axis, const Index3& v) {
  switch (axis) {
    case SliceAxis::Axial:
      return {v[0], v[1]};
    case SliceAxis::Coronal:
      return {v[0], g.size[2] - 1 - v[2]};
    case SliceAxis::Sagittal:
      return {v[1], g.size[2] - 1 - v[2]};
  }
  return {0, 0};
}

SliceView sliceThrough(const VolumeGeometry& g, SliceAxis axis, const Vec3& lps_mm) {
  const Vec3 index = g.lpsToIndex(lps_mm);
  const int a = acrossAxis(axis);
  return {axis, std::clamp<int64_t>(std::lround(index[a]), 0, g.size[a] - 1)};
}

osg::ref_ptr<osg::Image> sliceImage(const CtVolume& ct, const SliceView& view, const WindowLevel& window,
                                    const LabelOverlay& overlay, const std::vector<SeedMarker>& seeds,
                                    int marker_radius_px) {
  const VolumeGeometry& g = ct.geometry;
  assert(window.window > 0);
  assert(!overlay.labels || overlay.labels->image.voxels.size() == ct.voxels.size());
  assert(!overlay.confidence || overlay.confidence->voxels.size() == ct.voxels.size());
  const auto [width, height] = sliceSize(g, view.axis);
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(static_cast<int>(width), static_cast<int>(height), 1, GL_RGB, GL_UNSIGNED_BYTE);
  std::vector<const LabelInfo*> by_value(256, nullptr);
  if (overlay.labels)
    for (const LabelInfo& l : overlay.labels->table.labels) by_value[l.value] = &l;
  auto pixel = [&](int64_t column, int64_t row) {  // rows from the top, as the view shows them
    return image->data(static_cast<unsigned>(column), static_cast<unsigned>(height - 1 - row));
  };
  for (int64_t row = 0; row < height; ++row)
    for (int64_t column = 0; column < width; ++column) {
      const Index3 v = voxelAtPixel(g, view, column, row);
      const size_t offset = static_cast<size_t>(g.offset(v[0], v[1], v[2]));
      const uint8_t value = grey(ct.voxels[offset], window);
      uint8_t* p = pixel(column, row);
      p[0] = p[1] = p[2] = value;
      if (overlay.labels)
        if (const LabelInfo* bone = by_value[overlay.labels->image.voxels[offset]])
          for (int c = 0; c < 3; ++c) p[c] = mix(value, bone->color[static_cast<size_t>(c)], overlay.opacity);
      if (overlay.confidence && overlay.confidence->voxels[offset] < 100 && (row + column) % 2 == 0)
        for (int c = 0; c < 3; ++c)
          p[c] = static_cast<uint8_t>(std::lround(255 * kDoubtColour[static_cast<size_t>(c)]));
    }
  const int slice_axis = acrossAxis(view.axis);
  for (const SeedMarker& seed : seeds) {
    const Vec3 index = g.lpsToIndex(seed.lps_mm);
    if (std::abs(index[slice_axis] - static_cast<double>(view.index)) > 0.5) continue;
    const Index3 nearest{std::lround(index[0]), std::lround(index[1]), std::lround(index[2])};
    const auto [cx, cy] = pixelOfVoxel(g, view.axis, nearest);
    for (int64_t dy = -marker_radius_px; dy <= marker_radius_px; ++dy)
      for (int64_t dx = -marker_radius_px; dx <= marker_radius_px; ++dx) {
        const int64_t x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= width || y >= height || dx * dx + dy * dy > marker_radius_px * marker_radius_px)
          continue;
        uint8_t* p = pixel(x, y);
        for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(std::lround(255 * seed.colour[static_cast<size_t>(c)]));
      }
  }
  return image;
}

}  // namespace osteon::osgkit
