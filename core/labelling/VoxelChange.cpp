#include "labelling/VoxelChange.h"

#include <cassert>

namespace osteon::labelling {

void VoxelChange::add(int64_t offset, uint8_t before) {
  if (before == after_) return;
  assert(offset >= 0 && offset < (int64_t{1} << 32));
  const auto at = static_cast<uint32_t>(offset);
  if (!runs_.empty() && runs_.back().start + runs_.back().length == at) {
    ++runs_.back().length;
  } else {
    assert(runs_.empty() || runs_.back().start + runs_.back().length < at);
    runs_.push_back({at, 1});
  }
  before_.push_back(before);
}

size_t VoxelChange::bytes() const {
  return sizeof(*this) + runs_.capacity() * sizeof(Run) + before_.capacity() * sizeof(uint8_t);
}

void VoxelChange::shrinkToFit() {
  runs_.shrink_to_fit();
  before_.shrink_to_fit();
}

void VoxelChange::apply(LabelImage& image) const {
  forEachVoxel([&](int64_t v) { image.voxels[static_cast<size_t>(v)] = after_; });
}

void VoxelChange::revert(LabelImage& image) const {
  size_t n = 0;
  forEachVoxel([&](int64_t v) { image.voxels[static_cast<size_t>(v)] = before_[n++]; });
}

}  // namespace osteon::labelling
