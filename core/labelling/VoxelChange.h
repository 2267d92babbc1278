#pragma once
// The voxels one label edit changed, and nothing else: runs of consecutive
// offsets, what each voxel held before, and the one value they all hold after.
// An undo step of a brush stroke costs about one byte per changed voxel, not a
// copy of the label volume.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/Volume.h"

namespace osteon::labelling {

class VoxelChange {
 public:
  explicit VoxelChange(uint8_t after = 0) : after_(after) {}

  // Records that voxel `offset` goes from `before` to after(). Offsets must come
  // in increasing order (asserted); a voxel that already holds after() is skipped.
  void add(int64_t offset, uint8_t before);

  uint8_t after() const { return after_; }
  int64_t voxelCount() const { return static_cast<int64_t>(before_.size()); }
  bool empty() const { return before_.empty(); }
  size_t bytes() const;  // memory held
  void shrinkToFit();    // once complete: no spare capacity kept in the history

  // Writes after() into every changed voxel / puts back what each held.
  void apply(LabelImage& image) const;
  void revert(LabelImage& image) const;
  // Calls visit(offset) for each changed voxel, in increasing order.
  template <class Visit>
  void forEachVoxel(Visit&& visit) const {
    for (const Run& r : runs_)
      for (uint32_t n = 0; n < r.length; ++n) visit(static_cast<int64_t>(r.start) + n);
  }

 private:
  struct Run {
    uint32_t start = 0, length = 0;  // label volumes hold fewer than 2^32 voxels (io.max_voxels)
  };
  uint8_t after_;
  std::vector<Run> runs_;
  std::vector<uint8_t> before_;  // one per changed voxel, in run order
};

}  // namespace osteon::labelling
