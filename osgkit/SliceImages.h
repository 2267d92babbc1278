#pragma once
// CT and label slices as images for the studio's slice views: the CT through a
// window/level, the labels over it in their bones' colours, seed markers in the
// colour of their state. Slices run along the volume's index axes, as the scan
// was acquired, and are shown as radiologists read them: axial from the feet
// (the patient's left on the image's right, anterior at the top), coronal from
// the front, sagittal from the patient's left (anterior on the left); superior
// at the top of both. One pixel per voxel: the view's quad gives each pixel its
// size in mm.

#include <cstdint>
#include <vector>

#include <osg/Image>

#include "common/LabelTable.h"
#include "common/Volume.h"

namespace osteon::osgkit {

// Grey = 0 at level − window/2 and 255 at level + window/2, HU.
struct WindowLevel {
  double window = 1000, level = 400;
};
// 3D Slicer's CT presets.
inline constexpr WindowLevel kBoneWindow{1000, 400};
inline constexpr WindowLevel kSoftTissueWindow{400, 40};

enum class SliceAxis { Axial, Coronal, Sagittal };

struct SliceView {
  SliceAxis axis = SliceAxis::Axial;
  int64_t index = 0;  // the slice, along k (axial), j (coronal) or i (sagittal)
};

// The index axis a view's slices step along: k (axial), j (coronal) or i (sagittal).
int acrossAxis(SliceAxis axis);

// The image's width and height in pixels for a view of this grid.
std::pair<int64_t, int64_t> sliceSize(const VolumeGeometry& geometry, SliceAxis axis);
// The voxel under pixel (column, row from the top), and the pixel of a voxel.
Index3 voxelAtPixel(const VolumeGeometry& geometry, const SliceView& view, int64_t column, int64_t row);
std::pair<int64_t, int64_t> pixelOfVoxel(const VolumeGeometry& geometry, SliceAxis axis, const Index3& voxel);
// The view through the voxel nearest `lps_mm` (clamped into the volume).
SliceView sliceThrough(const VolumeGeometry& geometry, SliceAxis axis, const Vec3& lps_mm);

struct LabelOverlay {
  const LabelledVolume* labels = nullptr;  // on the CT's grid
  double opacity = 0.4;                    // of the bone colour over the grey, [0, 1]
  // Each voxel's confidence, 0..100 % (BoundaryConfidence.h), on the CT's grid:
  // voxels under 100 are hatched in kDoubtColour on every other pixel, over the labels.
  const Volume<uint8_t>* confidence = nullptr;
};
inline constexpr Rgb kDoubtColour{1, 0, 1};

struct SeedMarker {
  Vec3 lps_mm{0, 0, 0};
  Rgb colour{1, 1, 0};
};

// The slice as an RGB image (8 bits a channel; osg::Image rows from the bottom,
// so row 0 of the image is the view's bottom row). Seeds within half a slice of
// the view are drawn as filled discs of `marker_radius_px`.
osg::ref_ptr<osg::Image> sliceImage(const CtVolume& ct, const SliceView& view, const WindowLevel& window,
                                    const LabelOverlay& overlay = {}, const std::vector<SeedMarker>& seeds = {},
                                    int marker_radius_px = 3);

}  // namespace osteon::osgkit
