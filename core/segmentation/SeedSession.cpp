#include "segmentation/SeedSession.h"

#include <algorithm>

namespace osteon::segmentation {

Expected<std::vector<size_t>> SeedSession::candidatesInSlice(int64_t k) {
  const int64_t slices = ct_.smoothed.geometry.size[2];
  if (k < 0 || k >= slices)
    return badInput("slice " + std::to_string(k) + " is outside the volume (0.." + std::to_string(slices - 1) + ")");
  auto found = by_slice_.find(k);
  if (found != by_slice_.end()) return found->second;
  std::vector<size_t> ids;
  for (const CandidateSeed& c : findSeedsInSlice(ct_.smoothed, ct_.body ? &*ct_.body : nullptr, k, params_)) {
    ids.push_back(seeds_.size());
    seeds_.push_back({c, SeedState::Candidate, {}});
  }
  by_slice_[k] = ids;
  return ids;
}

Status SeedSession::checkId(size_t id) const {
  if (id >= seeds_.size()) return badInput("no candidate seed with id " + std::to_string(id));
  return {};
}

Expected<SessionSeed> SeedSession::seed(size_t id) const {
  if (Status s = checkId(id); !s) return s.error();
  return seeds_[id];
}

Status SeedSession::accept(size_t id, const std::string& bone) {
  if (Status s = checkId(id); !s) return s;
  if (bone.empty()) return badInput("a seed must be assigned to a named bone");
  seeds_[id].state = SeedState::Accepted;
  seeds_[id].bone = bone;
  if (std::find(bone_order_.begin(), bone_order_.end(), bone) == bone_order_.end()) bone_order_.push_back(bone);
  return {};
}

Status SeedSession::discard(size_t id) {
  if (Status s = checkId(id); !s) return s;
  seeds_[id].state = SeedState::Discarded;
  seeds_[id].bone.clear();
  return {};
}

std::vector<BoneSeeds> SeedSession::acceptedBones() const {
  std::vector<BoneSeeds> bones;
  for (const std::string& name : bone_order_) {
    BoneSeeds b;
    b.name = name;
    for (const SessionSeed& s : seeds_)
      if (s.state == SeedState::Accepted && s.bone == name) b.points_lps_mm.push_back(s.seed.lps_mm);
    if (!b.points_lps_mm.empty()) bones.push_back(std::move(b));
  }
  return bones;
}

}  // namespace osteon::segmentation
