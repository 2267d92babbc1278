#include "segmentation/GreyMorphology.h"

namespace osteon::segmentation {

void slidingExtremum(std::vector<int>& values, const Index3& size, int axis, int64_t reach, bool take_max) {
  const int64_t n = size[axis];
  const int64_t stride = axis == 0 ? 1 : axis == 1 ? size[0] : size[0] * size[1];
  const int u = axis == 0 ? 1 : 0, w = axis == 2 ? 1 : 2;
  std::vector<int> line(static_cast<size_t>(n)), out(static_cast<size_t>(n));
  std::vector<int64_t> deque(static_cast<size_t>(n));
  auto better = [&](int a, int b) { return take_max ? a >= b : a <= b; };
  for (int64_t b = 0; b < size[w]; ++b)
    for (int64_t a = 0; a < size[u]; ++a) {
      Index3 start{0, 0, 0};
      start[u] = a, start[w] = b;
      const int64_t base = (start[2] * size[1] + start[1]) * size[0] + start[0];
      for (int64_t i = 0; i < n; ++i) line[static_cast<size_t>(i)] = values[static_cast<size_t>(base + i * stride)];
      int64_t head = 0, tail = 0, next = 0;
      for (int64_t i = 0; i < n; ++i) {
        for (; next < n && next <= i + reach; ++next) {
          while (tail > head && better(line[static_cast<size_t>(next)],
                                       line[static_cast<size_t>(deque[static_cast<size_t>(tail - 1)])]))
            --tail;
          deque[static_cast<size_t>(tail++)] = next;
        }
        while (deque[static_cast<size_t>(head)] < i - reach) ++head;
        out[static_cast<size_t>(i)] = line[static_cast<size_t>(deque[static_cast<size_t>(head)])];
      }
      for (int64_t i = 0; i < n; ++i) values[static_cast<size_t>(base + i * stride)] = out[static_cast<size_t>(i)];
    }
}

void greyClosing(std::vector<int>& values, const Index3& size, const Index3& reach) {
  for (int a = 0; a < 3; ++a)
    if (reach[a] > 0) slidingExtremum(values, size, a, reach[a], true);
  for (int a = 0; a < 3; ++a)
    if (reach[a] > 0) slidingExtremum(values, size, a, reach[a], false);
}

ValuesInBox valuesInBox(const CtVolume& ct, const IndexBox& box) {
  ValuesInBox out;
  out.box = box.clippedTo(ct.geometry);
  out.size = out.box.extent();
  out.values.reserve(static_cast<size_t>(out.size[0] * out.size[1] * out.size[2]));
  for (int64_t z = out.box.lo[2]; z <= out.box.hi[2]; ++z)
    for (int64_t y = out.box.lo[1]; y <= out.box.hi[1]; ++y)
      for (int64_t x = out.box.lo[0]; x <= out.box.hi[0]; ++x) out.values.push_back(ct.at(x, y, z));
  return out;
}

}  // namespace osteon::segmentation
