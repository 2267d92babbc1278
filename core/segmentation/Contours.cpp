#include "segmentation/Contours.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace osteon::segmentation {
namespace {

// The boundary between pixels is a set of cracks: unit edges between pixel
// corners, each with one inside and one outside pixel. Corner (cx, cy) is the
// top-left corner of pixel (cx, cy). A crack is a corner plus a direction, with
// its inside pixel on the right of the direction of travel (y down).
enum Dir : int { kEast = 0, kSouth = 1, kWest = 2, kNorth = 3 };
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};
constexpr int turnRight(int d) { return (d + 1) % 4; }
constexpr int turnLeft(int d) { return (d + 3) % 4; }

// Offsets from a crack's start corner to its inside and outside pixels.
constexpr int kInsideDx[4] = {0, -1, -1, 0}, kInsideDy[4] = {0, 0, -1, -1};
constexpr int kOutsideDx[4] = {0, 0, -1, -1}, kOutsideDy[4] = {-1, 0, 0, -1};

class CrackGrid {
 public:
  explicit CrackGrid(const ContourField& f) : f_(f), corners_x_(f.width + 1) {}

  bool inside(int64_t x, int64_t y) const {
    return x >= 0 && y >= 0 && x < f_.width && y < f_.height && f_.values[y * f_.width + x] >= f_.level;
  }
  int64_t id(int64_t cx, int64_t cy, int d) const { return (cy * corners_x_ + cx) * 4 + d; }
  int64_t count() const { return corners_x_ * (f_.height + 1) * 4; }
  void decode(int64_t crack, int64_t& cx, int64_t& cy, int& d) const {
    d = static_cast<int>(crack % 4);
    cx = (crack / 4) % corners_x_;
    cy = (crack / 4) / corners_x_;
  }
  bool isBoundary(int64_t cx, int64_t cy, int d) const {
    return inside(cx + kInsideDx[d], cy + kInsideDy[d]) && !inside(cx + kOutsideDx[d], cy + kOutsideDy[d]);
  }

  // Where the field crosses the level between the crack's inside and outside pixel centres.
  Point2 vertex(int64_t cx, int64_t cy, int d) const {
    const int64_t ix = cx + kInsideDx[d], iy = cy + kInsideDy[d];
    const int64_t ox = cx + kOutsideDx[d], oy = cy + kOutsideDy[d];
    double t = 0.5;
    if (ox >= 0 && oy >= 0 && ox < f_.width && oy < f_.height) {
      const double fi = f_.values[iy * f_.width + ix], fo = f_.values[oy * f_.width + ox];
      if (fi > fo) t = std::clamp((fi - f_.level) / (fi - fo), 0.001, 0.999);
    }
    return {ix + t * static_cast<double>(ox - ix), iy + t * static_cast<double>(oy - iy)};
  }

  // The crack that follows (cx, cy, d) at its end corner, for 8-connected inside
  // pixels: left if the pixel ahead-left is inside, else straight if the pixel
  // ahead-right is, else right.
  int64_t next(int64_t cx, int64_t cy, int d) const {
    const int64_t ex = cx + kDx[d], ey = cy + kDy[d];
    const bool ahead_left = inside(ex + kOutsideDx[d], ey + kOutsideDy[d]);
    const bool ahead_right = inside(ex + kInsideDx[d], ey + kInsideDy[d]);
    const int nd = ahead_left ? turnLeft(d) : ahead_right ? d : turnRight(d);
    return id(ex, ey, nd);
  }

 private:
  const ContourField& f_;
  int64_t corners_x_;
};

Contour finish(std::vector<Point2> points) {
  Contour c;
  c.points = std::move(points);
  c.min = c.max = c.points.front();
  for (const Point2& p : c.points) {
    c.min = {std::min(c.min.x, p.x), std::min(c.min.y, p.y)};
    c.max = {std::max(c.max.x, p.x), std::max(c.max.y, p.y)};
  }
  return c;
}

// Marching-squares case table. A cell is centred on a pixel corner; its case has
// bit 0 for the top-left pixel inside, bit 1 top-right, bit 2 bottom-right, bit 3
// bottom-left. For each direction a crack can arrive in, the table gives the
// direction it leaves in (-1 = no crack arrives that way in this case). Built from
// the same turn rule as edge tracking, so both give the same contours.
struct CellCase {
  std::array<int, 4> leave_for_arrival{-1, -1, -1, -1};
};

constexpr std::array<CellCase, 16> buildCaseTable() {
  // Pixel around the corner that is on the inside / outside of a crack arriving in
  // direction d, and the pixels ahead of it, as cell bits.
  constexpr int kTL = 1, kTR = 2, kBR = 4, kBL = 8;
  constexpr int arrive_inside[4] = {kBL, kTL, kTR, kBR};
  constexpr int arrive_outside[4] = {kTL, kTR, kBR, kBL};
  constexpr int leave_inside[4] = {kBR, kBL, kTL, kTR};  // inside pixel of a crack leaving in d
  constexpr int leave_outside[4] = {kTR, kBR, kBL, kTL};
  std::array<CellCase, 16> table{};
  for (int c = 0; c < 16; ++c)
    for (int d = 0; d < 4; ++d) {
      if (!(c & arrive_inside[d]) || (c & arrive_outside[d])) continue;
      const bool ahead_left = c & leave_outside[d];
      const bool ahead_right = c & leave_inside[d];
      table[static_cast<size_t>(c)].leave_for_arrival[static_cast<size_t>(d)] = ahead_left    ? (d + 3) % 4
                                                                                : ahead_right ? d
                                                                                              : (d + 1) % 4;
    }
  return table;
}
constexpr std::array<CellCase, 16> kCellCases = buildCaseTable();

}  // namespace

double Contour::area() const {
  double twice = 0;
  for (size_t i = 0, n = points.size(); i < n; ++i) {
    const Point2& a = points[i];
    const Point2& b = points[(i + 1) % n];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice) / 2;
}

std::vector<Contour> trackEdges(const ContourField& field) {
  const CrackGrid grid(field);
  std::vector<bool> traced(static_cast<size_t>(grid.count()), false);
  std::vector<Contour> contours;
  // Every boundary crack is met from its inside pixel; top edges are enough to
  // find every loop, because each closed loop around 8-connected pixels has one.
  for (int64_t y = 0; y < field.height; ++y)
    for (int64_t x = 0; x < field.width; ++x) {
      if (!grid.inside(x, y) || grid.inside(x, y - 1)) continue;
      const int64_t start = grid.id(x, y, kEast);
      if (traced[static_cast<size_t>(start)]) continue;
      std::vector<Point2> points;
      int64_t crack = start;
      do {
        traced[static_cast<size_t>(crack)] = true;
        int64_t cx, cy;
        int d;
        grid.decode(crack, cx, cy, d);
        points.push_back(grid.vertex(cx, cy, d));
        crack = grid.next(cx, cy, d);
      } while (crack != start);
      contours.push_back(finish(std::move(points)));
    }
  return contours;
}

std::vector<Contour> marchingSquares(const ContourField& field) {
  const CrackGrid grid(field);
  // Pass 1, cell by cell: link each crack arriving at a cell's centre to the one
  // leaving it.
  std::vector<int64_t> next(static_cast<size_t>(grid.count()), -1);
  for (int64_t cy = 0; cy <= field.height; ++cy)
    for (int64_t cx = 0; cx <= field.width; ++cx) {
      const int cell = (grid.inside(cx - 1, cy - 1) ? 1 : 0) | (grid.inside(cx, cy - 1) ? 2 : 0) |
                       (grid.inside(cx, cy) ? 4 : 0) | (grid.inside(cx - 1, cy) ? 8 : 0);
      if (cell == 0 || cell == 15) continue;
      for (int d = 0; d < 4; ++d) {
        const int leave = kCellCases[static_cast<size_t>(cell)].leave_for_arrival[static_cast<size_t>(d)];
        if (leave < 0) continue;
        next[static_cast<size_t>(grid.id(cx - kDx[d], cy - kDy[d], d))] = grid.id(cx, cy, leave);
      }
    }
  // Pass 2: follow the links into closed loops.
  std::vector<Contour> contours;
  std::vector<bool> used(next.size(), false);
  for (int64_t start = 0; start < grid.count(); ++start) {
    if (next[static_cast<size_t>(start)] < 0 || used[static_cast<size_t>(start)]) continue;
    std::vector<Point2> points;
    for (int64_t crack = start; !used[static_cast<size_t>(crack)]; crack = next[static_cast<size_t>(crack)]) {
      used[static_cast<size_t>(crack)] = true;
      int64_t cx, cy;
      int d;
      grid.decode(crack, cx, cy, d);
      points.push_back(grid.vertex(cx, cy, d));
    }
    contours.push_back(finish(std::move(points)));
  }
  return contours;
}

std::vector<Contour> extractContours(const ContourField& field, ContourMethod method) {
  return method == ContourMethod::EdgeTracking ? trackEdges(field) : marchingSquares(field);
}

}  // namespace osteon::segmentation
