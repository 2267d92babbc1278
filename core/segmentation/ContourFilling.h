#pragma once
// Stage 6, the paper's Algorithm 3: external contours found by the Jordan-curve
// test and flooded, so a bone's trabecular interior and marrow become bone.

#include <cstdint>
#include <vector>

#include "common/Progress.h"
#include "segmentation/Contours.h"
#include "segmentation/RegionGrowing.h"

namespace osteon::segmentation {

// Jordan-curve test: whether p lies inside the closed polygon (ray crossing, a
// ray towards +x; points exactly on an edge may go either way).
bool insidePolygon(const Contour& polygon, Point2 p);

// For each contour, whether it is external: enclosed by an even number of the
// other contours (0 for an outline, 2 for an island in a hole…). Only pairs whose
// bounding boxes nest are tested.
std::vector<bool> classifyExternal(const std::vector<Contour>& contours);

// Sets fill[x + y * width] = value for every pixel whose centre lies inside the
// polygon (scanline even-odd over its edges).
void fillPolygon(const Contour& polygon, int64_t width, int64_t height, RegionId value, RegionId* fill);

// fillExternalContours asserts close_gaps_px >= 0.
struct FillOptions {
  ContourMethod method = ContourMethod::MarchingSquares;
  float level = 0;  // contour level, HU: the bone range's lower bound
  // Broken cortex: a bone's pixels are also closed (a square of ±close_gaps_px),
  // and a hole that only the closing encloses is filled when its median HU is
  // above min_hole_hu: a vertebral body behind a ring with gaps is, the spinal
  // canal (cord and fluid, soft-tissue HU) inside an arch is not. 0 = off.
  int close_gaps_px = 0;
  float min_hole_hu = 0;
  // And a pixel of a crease the closing covers, when the bone's in the slices on
  // both sides, is filled above this (the scan's own bone level), HU.
  float min_crease_hu = 0;
};

// After Algorithm 3: every unfilled voxel above min_hu that a bone encloses both in
// its coronal and in its sagittal slice joins it (a cortex broken in an axial
// slice is usually whole across the other two axes; a pocket in the bone's
// surface is enclosed in one of them at most). Returns the voxels added.
int64_t fillAcrossOtherAxes(RegionVolume& filled, const CtVolume& smoothed, float min_hu);

// Algorithm 3 on a whole volume: for every slice and every region id in it, the
// id's pixels' contours (the smoothed HU where the pixel carries the id, below the
// level elsewhere) are classified and the external ones filled into the result.
// A filled pixel never takes over a pixel of another id. Slices run in parallel.
RegionVolume fillExternalContours(const RegionVolume& regions, const CtVolume& smoothed, const FillOptions& options,
                                  const ProgressFn& progress = {});

}  // namespace osteon::segmentation
