#include "segmentation/BoneChecks.h"

#include <algorithm>
#include <cmath>

namespace osteon::segmentation {

std::vector<std::string> BoneChecks::flags(const LabelTable& table) const {
  std::vector<std::string> out;
  if (border_area_mm2 > 0) out.push_back("reaches-border");
  if (leak_slice >= 0) out.push_back("leak-suspected-at-slice-" + std::to_string(leak_slice));
  if (metal_nearby) out.push_back("metal-nearby");
  for (const Contact& c : contacts) {
    const LabelInfo* other = table.findByValue(c.other);
    out.push_back("wide-contact-with-" + (other ? other->name : std::to_string(c.other)));
  }
  return out;
}

std::vector<BoneChecks> checkBones(const LabelImage& labels, const CtVolume& smoothed, const CheckLimits& limits) {
  const VolumeGeometry& g = labels.geometry;
  const int64_t nx = g.size[0], ny = g.size[1], nz = g.size[2];
  const double sx = g.spacing_mm[0], sy = g.spacing_mm[1], sz = g.spacing_mm[2];
  std::vector<BoneChecks> checks(256);
  std::vector<std::vector<int64_t>> slice_area(256, std::vector<int64_t>(static_cast<size_t>(nz), 0));
  std::vector<std::vector<double>> contact(256, std::vector<double>(256, 0.0));
  std::vector<IndexBox> boxes(256);
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) {
        const uint8_t l = labels.at(i, j, k);
        if (l == 0) continue;
        ++slice_area[l][static_cast<size_t>(k)];
        boxes[l].include({i, j, k});
        BoneChecks& c = checks[l];
        if (i == 0 || i == nx - 1) c.border_area_mm2 += sy * sz;
        if (j == 0 || j == ny - 1) c.border_area_mm2 += sx * sz;
        if (k == 0 || k == nz - 1) c.border_area_mm2 += sx * sy;
        // Faces shared with another bone, each counted once (towards +i, +j, +k).
        if (i + 1 < nx && labels.at(i + 1, j, k) != 0 && labels.at(i + 1, j, k) != l)
          contact[l][labels.at(i + 1, j, k)] += sy * sz;
        if (j + 1 < ny && labels.at(i, j + 1, k) != 0 && labels.at(i, j + 1, k) != l)
          contact[l][labels.at(i, j + 1, k)] += sx * sz;
        if (k + 1 < nz && labels.at(i, j, k + 1) != 0 && labels.at(i, j, k + 1) != l)
          contact[l][labels.at(i, j, k + 1)] += sx * sy;
      }
  const double pixel_area = sx * sy;
  Index3 reach;
  for (int a = 0; a < 3; ++a) reach[a] = static_cast<int64_t>(std::ceil(limits.metal_margin_mm / g.spacing_mm[a]));
  for (int l = 1; l < 256; ++l) {
    BoneChecks& c = checks[static_cast<size_t>(l)];
    const IndexBox& box = boxes[static_cast<size_t>(l)];
    if (box.empty()) continue;
    const std::vector<int64_t>& area = slice_area[static_cast<size_t>(l)];
    // Only in the bone's body: at its ends the area grows from nothing anyway.
    std::vector<int64_t> present;
    for (int64_t k = box.lo[2]; k <= box.hi[2]; ++k)
      if (area[static_cast<size_t>(k)] > 0) present.push_back(area[static_cast<size_t>(k)]);
    std::nth_element(present.begin(), present.begin() + present.size() / 2, present.end());
    const double median_area = static_cast<double>(present[present.size() / 2]) * pixel_area;
    for (int64_t k = box.lo[2] + 1; k <= box.hi[2] && c.leak_slice < 0; ++k) {
      const double before = static_cast<double>(area[static_cast<size_t>(k - 1)]) * pixel_area;
      const double now = static_cast<double>(area[static_cast<size_t>(k)]) * pixel_area;
      // Either direction: a leak shows where it starts, whichever way the slices run.
      const double small = std::min(before, now), large = std::max(before, now);
      if (small >= limits.leak_min_fraction_of_median * median_area && large > limits.leak_area_ratio * small &&
          large - small >= limits.leak_min_step_mm2)
        c.leak_slice = now > before ? k : k - 1;
    }
    const IndexBox around = box.grownBy(reach).clippedTo(g);
    for (int64_t k = around.lo[2]; k <= around.hi[2]; ++k)
      for (int64_t j = around.lo[1]; j <= around.hi[1]; ++j)
        for (int64_t i = around.lo[0]; i <= around.hi[0]; ++i) c.max_hu = std::max<int>(c.max_hu, smoothed.at(i, j, k));
    c.metal_nearby = c.max_hu >= limits.metal_hu;
    for (int m = 1; m < 256; ++m) {
      const double shared = contact[static_cast<size_t>(l)][static_cast<size_t>(m)] +
                            contact[static_cast<size_t>(m)][static_cast<size_t>(l)];
      if (m != l && shared > limits.wide_contact_mm2) c.contacts.push_back({static_cast<uint8_t>(m), shared});
    }
  }
  return checks;
}

}  // namespace osteon::segmentation
