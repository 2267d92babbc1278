#include "segmentation/ContourFilling.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>

#include "common/Parallel.h"
#include "segmentation/GreyMorphology.h"
#include "segmentation/SliceOutside.h"

namespace osteon::segmentation {
namespace {

bool boxContains(const Contour& outer, const Contour& inner) {
  return outer.min.x <= inner.min.x && outer.min.y <= inner.min.y && outer.max.x >= inner.max.x &&
         outer.max.y >= inner.max.y;
}

// A pixel of the box around one bone: unclaimed, the bone's, or another bone's.
constexpr uint8_t kFree = 0, kMine = 1, kOther = 2;

struct Box {
  int64_t x0, y0, x1, y1;  // inclusive
};

// Holes that closing the id's pixels encloses and the contours did not: filled
// into `filled` (box coordinates) when their median HU is above min_hole_hu,
// with the closing's pixels around them (the gaps in the cortex). So are the
// closing's other pixels above min_crease_hu that are the id's in the slices on
// both sides (`beside`, full slices, null at the volume's ends): trabecular bone
// in a crease of the cortex that opens onto the canal (the basivertebral
// foramen) is enclosed by no contour but lies inside the bone in 3D, while a
// vessel or soft tissue in a groove runs along the bone, outside it.
void fillHolesBehindGaps(RegionId id, const std::vector<uint8_t>& mask, int64_t w, int64_t h, const int16_t* hu,
                         const RegionId* const beside[2], int64_t width, int64_t x0, int64_t y0,
                         const FillOptions& options, std::vector<RegionId>& filled) {
  std::vector<int> closed(mask.size());
  for (size_t p = 0; p < mask.size(); ++p) closed[p] = mask[p] == kMine;
  greyClosing(closed, {w, h, 1}, {options.close_gaps_px, options.close_gaps_px, 0});
  // Another bone's pixels wall a hole in too: a neighbour's fragment in the rim
  // (partial volume at 3 mm) does not open the body to the outside.
  std::vector<uint8_t> outside;
  markOutside(
      w, h, [&](int64_t p) { return closed[static_cast<size_t>(p)] != 0 || mask[static_cast<size_t>(p)] == kOther; },
      outside);
  std::vector<uint8_t> seen(mask.size(), 0);
  std::vector<int64_t> hole;
  std::vector<int> values;
  // A pixel of a hole only the closing encloses, not yet looked at.
  auto candidate = [&](int64_t p) {
    return !closed[static_cast<size_t>(p)] && !outside[static_cast<size_t>(p)] && !seen[static_cast<size_t>(p)] &&
           mask[static_cast<size_t>(p)] != kOther && filled[static_cast<size_t>(p)] != id;
  };
  for (int64_t start = 0; start < w * h; ++start) {
    if (!candidate(start)) continue;
    hole.assign(1, start);
    seen[static_cast<size_t>(start)] = 1;
    int64_t walled_by_me = 0, walled_by_others = 0;
    for (size_t n = 0; n < hole.size(); ++n) {
      const int64_t p = hole[n], x = p % w, y = p / w;
      const int64_t next[4] = {x > 0 ? p - 1 : -1, x + 1 < w ? p + 1 : -1, y > 0 ? p - w : -1, y + 1 < h ? p + w : -1};
      for (int64_t q : next) {
        if (q < 0) continue;
        if (candidate(q)) {
          seen[static_cast<size_t>(q)] = 1, hole.push_back(q);
        } else if (mask[static_cast<size_t>(q)] == kOther) {
          ++walled_by_others;
        } else if (closed[static_cast<size_t>(q)]) {
          ++walled_by_me;
        }
      }
    }
    // A hole walled mostly by another bone is that bone's to fill.
    if (walled_by_others > walled_by_me) continue;
    values.clear();
    for (int64_t p : hole) values.push_back(hu[(y0 + p / w) * width + (x0 + p % w)]);
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    if (static_cast<float>(values[values.size() / 2]) <= options.min_hole_hu) continue;
    // The hole, and the closing's own pixels that touch it: the gaps themselves.
    std::vector<int64_t> grown = hole;
    for (int64_t p : hole) filled[static_cast<size_t>(p)] = id;
    for (size_t n = 0; n < grown.size(); ++n) {
      const int64_t x = grown[n] % w, y = grown[n] / w;
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx) {
          const int64_t nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const size_t q = static_cast<size_t>(ny * w + nx);
          if (!closed[q] || mask[q] || filled[q] == id) continue;
          filled[q] = id;
          grown.push_back(static_cast<int64_t>(q));
        }
    }
  }
  if (!beside[0] || !beside[1]) return;
  for (int64_t p = 0; p < w * h; ++p) {
    const size_t i = static_cast<size_t>(p);
    const int64_t q = (y0 + p / w) * width + (x0 + p % w);
    if (closed[i] && mask[i] == kFree && beside[0][q] == id && beside[1][q] == id &&
        static_cast<float>(hu[q]) > options.min_crease_hu)
      filled[i] = id;
  }
}

Box unitedBox(const Box& a, const Box& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

Box grownBox(const Box& b, int64_t margin, int64_t width, int64_t height) {
  return {std::max<int64_t>(0, b.x0 - margin), std::max<int64_t>(0, b.y0 - margin), std::min(width - 1, b.x1 + margin),
          std::min(height - 1, b.y1 + margin)};
}

// The claimed pixels of a slice in 8-connected pieces, whatever their ids: a
// bone's pixels and the neighbour's that wall them in are one piece.
struct SlicePieces {
  std::vector<int32_t> piece;  // per pixel, -1 unclaimed
  std::vector<Box> boxes;      // per piece
};

SlicePieces claimedPieces(const RegionId* claim, int64_t width, int64_t height) {
  SlicePieces out;
  out.piece.assign(static_cast<size_t>(width * height), -1);
  std::vector<int64_t> stack;
  for (int64_t start = 0; start < width * height; ++start) {
    if (claim[start] == 0 || out.piece[static_cast<size_t>(start)] >= 0) continue;
    const int32_t id = static_cast<int32_t>(out.boxes.size());
    out.boxes.push_back({start % width, start / width, start % width, start / width});
    out.piece[static_cast<size_t>(start)] = id;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int64_t p = stack.back(), x = p % width, y = p / width;
      stack.pop_back();
      out.boxes.back() = unitedBox(out.boxes.back(), {x, y, x, y});
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx) {
          const int64_t nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const int64_t q = ny * width + nx;
          if (claim[q] == 0 || out.piece[static_cast<size_t>(q)] >= 0) continue;
          out.piece[static_cast<size_t>(q)] = id;
          stack.push_back(q);
        }
    }
  }
  return out;
}

// Where an id's holes are looked for: its box and the gap closing's reach, grown
// over every piece of claimed pixels that reaches into it. A neighbour's pixels
// in the rim wall the bone's interior in only when the whole wall is inside the
// box: cut at the box's edge, the interior would open onto the outside there
// (a fibula's front that took an arc of the tibia's cortex: at 0.35 mm, 15 % of
// a fractured tibia was lost so).
Box holeSearchBox(const Box& box, const SlicePieces& pieces, int64_t margin, int64_t width, int64_t height) {
  const Box reach = grownBox(box, margin, width, height);
  Box out = box;
  std::vector<bool> seen(pieces.boxes.size(), false);
  for (int64_t y = reach.y0; y <= reach.y1; ++y)
    for (int64_t x = reach.x0; x <= reach.x1; ++x) {
      const int32_t p = pieces.piece[static_cast<size_t>(y * width + x)];
      if (p < 0 || seen[static_cast<size_t>(p)]) continue;
      seen[static_cast<size_t>(p)] = true;
      out = unitedBox(out, pieces.boxes[static_cast<size_t>(p)]);
    }
  return out;
}

// Algorithm 3 for one id in one slice, within the id's hole-search box plus a
// margin (one pixel, so the interpolation sees the pixels around it, and the
// gap closing's reach).
void fillIdInSlice(RegionId id, const Box& box, const RegionId* claim, const RegionId* const beside[2],
                   const int16_t* hu, int64_t width, int64_t height, const FillOptions& options, RegionId* out) {
  const Box area = grownBox(box, 1 + options.close_gaps_px, width, height);
  const int64_t x0 = area.x0, y0 = area.y0, x1 = area.x1, y1 = area.y1;
  const int64_t w = x1 - x0 + 1, h = y1 - y0 + 1;
  // The id's own pixels keep their HU; every other pixel is pushed below the level,
  // so the contours are this id's and nobody else's.
  std::vector<float> values(static_cast<size_t>(w * h));
  for (int64_t y = 0; y < h; ++y)
    for (int64_t x = 0; x < w; ++x) {
      const int64_t p = (y0 + y) * width + (x0 + x);
      const float v = static_cast<float>(hu[p]);
      values[static_cast<size_t>(y * w + x)] =
          claim[p] == id ? std::max(v, options.level) : std::min(v, options.level - 1);
    }
  const ContourField field{values.data(), w, h, options.level};
  const std::vector<Contour> contours = extractContours(field, options.method);
  const std::vector<bool> external = classifyExternal(contours);
  std::vector<RegionId> filled(values.size(), 0);
  for (size_t c = 0; c < contours.size(); ++c)
    if (external[c]) fillPolygon(contours[c], w, h, id, filled.data());
  if (options.close_gaps_px > 0) {
    std::vector<uint8_t> mask(values.size());
    for (int64_t y = 0; y < h; ++y)
      for (int64_t x = 0; x < w; ++x) {
        const RegionId c = claim[(y0 + y) * width + (x0 + x)];
        mask[static_cast<size_t>(y * w + x)] = c == id ? kMine : c != 0 ? kOther : kFree;
      }
    fillHolesBehindGaps(id, mask, w, h, hu, beside, width, x0, y0, options, filled);
  }
  for (int64_t y = 0; y < h; ++y)
    for (int64_t x = 0; x < w; ++x) {
      const int64_t p = (y0 + y) * width + (x0 + x);
      const bool mine = filled[static_cast<size_t>(y * w + x)] == id || claim[p] == id;
      if (mine && (claim[p] == 0 || claim[p] == id) && out[p] == 0) out[p] = id;
    }
}

}  // namespace

bool insidePolygon(const Contour& polygon, Point2 p) {
  bool inside = false;
  const std::vector<Point2>& v = polygon.points;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y)) {
      const double x = v[j].x + (p.y - v[j].y) * (v[i].x - v[j].x) / (v[i].y - v[j].y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

std::vector<bool> classifyExternal(const std::vector<Contour>& contours) {
  // Sorted by box width, a contour can only lie inside those before it.
  std::vector<size_t> order(contours.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return contours[a].max.x - contours[a].min.x > contours[b].max.x - contours[b].min.x;
  });
  std::vector<bool> external(contours.size(), true);
  for (size_t n = 0; n < order.size(); ++n) {
    const Contour& c = contours[order[n]];
    int depth = 0;
    for (size_t m = 0; m < n; ++m) {
      const Contour& other = contours[order[m]];
      if (boxContains(other, c) && insidePolygon(other, c.points.front())) ++depth;
    }
    external[order[n]] = depth % 2 == 0;
  }
  return external;
}

void fillPolygon(const Contour& polygon, int64_t width, int64_t height, RegionId value, RegionId* fill) {
  const std::vector<Point2>& v = polygon.points;
  const int64_t y_first = std::max<int64_t>(0, static_cast<int64_t>(std::ceil(polygon.min.y)));
  const int64_t y_last = std::min<int64_t>(height - 1, static_cast<int64_t>(std::floor(polygon.max.y)));
  std::vector<double> crossings;
  for (int64_t y = y_first; y <= y_last; ++y) {
    crossings.clear();
    const double yc = static_cast<double>(y);
    for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
      if ((v[i].y > yc) != (v[j].y > yc))
        crossings.push_back(v[j].x + (yc - v[j].y) * (v[i].x - v[j].x) / (v[i].y - v[j].y));
    std::sort(crossings.begin(), crossings.end());
    for (size_t c = 0; c + 1 < crossings.size(); c += 2) {
      const int64_t x_from = std::max<int64_t>(0, static_cast<int64_t>(std::ceil(crossings[c])));
      const int64_t x_to = std::min<int64_t>(width - 1, static_cast<int64_t>(std::ceil(crossings[c + 1])) - 1);
      for (int64_t x = x_from; x <= x_to; ++x) fill[y * width + x] = value;
    }
  }
}

RegionVolume fillExternalContours(const RegionVolume& regions, const CtVolume& smoothed, const FillOptions& options,
                                  const ProgressFn& progress) {
  assert(options.close_gaps_px >= 0);
  const VolumeGeometry& g = regions.geometry;
  const int64_t width = g.size[0], height = g.size[1], slice_pixels = width * height;
  RegionVolume out(g);
  std::atomic<int64_t> done{0};
  std::mutex progress_mutex;
  parallelFor(0, g.size[2], [&](int64_t k) {
    const RegionId* claim = regions.voxels.data() + k * slice_pixels;
    std::map<RegionId, Box> boxes;
    for (int64_t y = 0; y < height; ++y)
      for (int64_t x = 0; x < width; ++x) {
        const RegionId id = claim[y * width + x];
        if (id == 0) continue;
        auto [it, fresh] = boxes.try_emplace(id, Box{x, y, x, y});
        if (!fresh) it->second = unitedBox(it->second, {x, y, x, y});
      }
    const RegionId* const beside[2] = {k > 0 ? claim - slice_pixels : nullptr,
                                       k + 1 < g.size[2] ? claim + slice_pixels : nullptr};
    const SlicePieces pieces = options.close_gaps_px > 0 ? claimedPieces(claim, width, height) : SlicePieces{};
    for (const auto& [id, box] : boxes)
      fillIdInSlice(
          id, options.close_gaps_px > 0 ? holeSearchBox(box, pieces, 1 + options.close_gaps_px, width, height) : box,
          claim, beside, smoothed.voxels.data() + k * slice_pixels, width, height, options,
          out.voxels.data() + k * slice_pixels);
    const int64_t finished = ++done;
    if (finished % 8 == 0 || finished == g.size[2]) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      report(progress, "filling", static_cast<double>(finished) / static_cast<double>(g.size[2]));
    }
  });
  return out;
}

int64_t fillAcrossOtherAxes(RegionVolume& filled, const CtVolume& smoothed, float min_hu) {
  const VolumeGeometry& g = filled.geometry;
  std::map<RegionId, IndexBox> boxes;
  for (size_t v = 0; v < filled.voxels.size(); ++v) {
    const RegionId id = filled.voxels[v];
    if (id == 0) continue;
    boxes[id].include(g.indexOf(static_cast<int64_t>(v)));
  }
  int64_t added = 0;
  for (const auto& [id, box] : boxes) {
    // The id's box with a one-voxel margin, so that its outside is outside.
    const IndexBox around = box.grownBy({1, 1, 1});
    const Index3& lo = around.lo;
    VolumeGeometry local = g;
    local.size = around.extent();
    Volume<uint8_t> mask(local, 0);
    for (int64_t z = 0; z < local.size[2]; ++z)
      for (int64_t y = 0; y < local.size[1]; ++y)
        for (int64_t x = 0; x < local.size[0]; ++x) {
          const Index3 i{x + lo[0], y + lo[1], z + lo[2]};
          if (g.contains(i)) mask.at(x, y, z) = filled.at(i[0], i[1], i[2]) == id;
        }
    Volume<uint8_t> coronal(local, 0), sagittal(local, 0);
    fillHolesAcross(mask, 1, coronal);
    fillHolesAcross(mask, 0, sagittal);
    for (int64_t z = 0; z < local.size[2]; ++z)
      for (int64_t y = 0; y < local.size[1]; ++y)
        for (int64_t x = 0; x < local.size[0]; ++x) {
          const Index3 i{x + lo[0], y + lo[1], z + lo[2]};
          const bool enclosed_in_both = coronal.at(x, y, z) && sagittal.at(x, y, z);
          if (!enclosed_in_both || mask.at(x, y, z) || !g.contains(i)) continue;
          RegionId& voxel = filled.at(i[0], i[1], i[2]);
          if (voxel != 0 || static_cast<float>(smoothed.at(i[0], i[1], i[2])) <= min_hu) continue;
          voxel = id;
          ++added;
        }
  }
  return added;
}

}  // namespace osteon::segmentation
