#pragma once
// Stage 5: closed contours of a region in a slice, with sub-pixel vertices.

#include <cstdint>
#include <vector>

#include "segmentation/SegmentationParams.h"

namespace osteon::segmentation {

// A point in a slice, in pixels: pixel (i, j) has its centre at (i, j).
struct Point2 {
  double x = 0, y = 0;
};

// A closed polygon: the last point joins the first. The inside lies to the right
// when walking the points with x to the right and y down (so an external contour
// runs clockwise on screen), but callers should not rely on that: Algorithm 3
// decides inner versus external by the Jordan-curve test.
struct Contour {
  std::vector<Point2> points;
  Point2 min, max;  // bounding box

  double area() const;  // enclosed area, pixels², always positive
};

// A scalar field on width × height pixels; `level` splits inside (value >= level)
// from outside. Pixels beyond the border are outside, so every contour is closed.
// Inside pixels that touch only diagonally are one region (8-connected, as the
// regions are grown). A vertex sits on the segment between an inside and an
// outside pixel centre, where the linear interpolation of the field crosses
// `level` (halfway when the outside pixel lies beyond the border).
struct ContourField {
  const float* values = nullptr;
  int64_t width = 0, height = 0;
  float level = 0;
};

// Marching squares: every 2×2 cell of pixel centres gives its segments from a case
// table; the segments are then linked into loops.
std::vector<Contour> marchingSquares(const ContourField& field);

// Edge tracking: from each untraced boundary edge between an inside and an
// outside pixel, walks the boundary edge by edge (turning left, straight or right
// by the two pixels ahead) until it returns to its start.
std::vector<Contour> trackEdges(const ContourField& field);

std::vector<Contour> extractContours(const ContourField& field, ContourMethod method);

}  // namespace osteon::segmentation
