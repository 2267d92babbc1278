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

}  // namespace osteon::segmentation
