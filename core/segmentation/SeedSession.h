#pragma once
// The seed validation a user does interactively: list the candidate seeds of a
// slice, accept or discard each, and assign accepted ones to named bones. The
// accepted seeds then go to segmentFromSeeds().

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "common/BoneSeeds.h"
#include "common/Expected.h"
#include "segmentation/Segmenter.h"

namespace osteon::segmentation {

enum class SeedState { Candidate, Accepted, Discarded };

struct SessionSeed {
  CandidateSeed seed;
  SeedState state = SeedState::Candidate;
  std::string bone;  // when accepted
};

// Seed ids are stable for the session's lifetime. `ct` and `params` must outlive it.
class SeedSession {
 public:
  SeedSession(const PreparedCt& ct, const SegmentationParams& params) : ct_(ct), params_(params) {}

  // Ids of the candidate seeds of slice k (searched on first request).
  Expected<std::vector<size_t>> candidatesInSlice(int64_t k);
  Expected<SessionSeed> seed(size_t id) const;

  // Accepts the seed as a seed of `bone` (named by the user; created on first use).
  // Accepting an accepted seed again moves it to the other bone.
  Status accept(size_t id, const std::string& bone);
  Status assign(size_t id, const std::string& bone) { return accept(id, bone); }
  Status discard(size_t id);

  // Accepted seeds grouped by bone, bones in the order they were first named.
  std::vector<BoneSeeds> acceptedBones() const;

 private:
  Status checkId(size_t id) const;

  const PreparedCt& ct_;
  const SegmentationParams& params_;
  std::vector<SessionSeed> seeds_;
  std::map<int64_t, std::vector<size_t>> by_slice_;
  std::vector<std::string> bone_order_;
};

}  // namespace osteon::segmentation
