#pragma once
// The seed validation a user does interactively (the paper's §3.3): candidate
// seeds found by the search, accepted into named bones or discarded, seeds added
// where a bone has none, moved and deleted. Every change is one undo step, named
// as a history panel shows it ("accept 3 seeds into femur"). The accepted seeds
// then go to segmentFromSeeds().
//
// Seed ids are stable for the session's lifetime; a deleted seed's id is not
// reused. Positions are LPS mm. `ct` and `params` must outlive the session. Not
// thread-safe: one thread drives a session (the search may run on another and
// hand its candidates in with addCandidates).

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/BoneSeeds.h"
#include "common/Expected.h"
#include "segmentation/RegionGrowing.h"
#include "segmentation/Segmenter.h"

namespace osteon::segmentation {

struct SessionSeed {
  CandidateSeed seed;  // where it is; for a seed the user placed, area and mean HU are 0
  SeedState state = SeedState::Candidate;
  std::string bone;  // when accepted
  bool placed_by_user = false;
};

class SeedSession {
 public:
  SeedSession(const PreparedCt& ct, const SegmentationParams& params) : ct_(ct), params_(params) {}

  // Ids of the candidate seeds of slice k, searched on first request (a query,
  // not an undo step) unless addCandidates covered it.
  Expected<std::vector<size_t>> candidatesInSlice(int64_t k);
  Expected<SessionSeed> seed(size_t id) const;  // refused for a deleted seed
  // Every seed that exists, in id order.
  std::vector<size_t> ids() const;

  // The search's candidates for every slice (findAllSeeds), as one step. Slices
  // already searched keep their seeds and get none of these.
  size_t addCandidates(const std::vector<CandidateSeed>& candidates);
  // A seed the user places at `lps_mm` (anywhere in a bone), accepted into `bone`.
  Expected<size_t> addSeed(const Vec3& lps_mm, const std::string& bone);

  // Accepts the seeds as seeds of `bone` (named by the user; created on first use),
  // as one step. Accepting an accepted seed again moves it to the other bone.
  Status accept(size_t id, const std::string& bone) { return accept(std::vector<size_t>{id}, bone); }
  Status accept(const std::vector<size_t>& ids, const std::string& bone);
  Status assign(size_t id, const std::string& bone) { return accept(id, bone); }
  Status discard(size_t id) { return discard(std::vector<size_t>{id}); }
  Status discard(const std::vector<size_t>& ids);
  Status move(size_t id, const Vec3& lps_mm);
  Status remove(const std::vector<size_t>& ids);

  // Seeds within radius_mm of a point / in a box of LPS mm / in slice k, of any
  // state unless `only` is given; in id order.
  std::vector<size_t> near(const Vec3& lps_mm, double radius_mm, std::optional<SeedState> only = {}) const;
  // The seed nearest the point within radius_mm, of any state; none when none is that near.
  std::optional<size_t> nearest(const Vec3& lps_mm, double radius_mm) const;
  std::vector<size_t> inBox(const Vec3& lo_lps_mm, const Vec3& hi_lps_mm, std::optional<SeedState> only = {}) const;
  std::vector<size_t> inSlice(int64_t k, std::optional<SeedState> only = {}) const;
  // The seed and the candidates connected to it, in id order: seeds of
  // neighbouring slices are connected when their regions overlap (a seed's region
  // as the search grew it: the pixels of its slice in the cortical range
  // 8-connected to it), so the chain follows one bone's cortex slice after slice.
  // It goes on through seeds of any state.
  std::vector<size_t> connectedGroup(size_t id) const;

  // Accepted seeds grouped by bone, bones in the order they were first named.
  std::vector<BoneSeeds> acceptedBones() const;
  // Every seed as point lists with their states (for a .mrk.json file): accepted
  // ones by bone, then the lists "candidates" and "discarded".
  std::vector<BoneSeeds> allAsLists() const;
  // The lists' points as seeds with their states, as one step (reopening a file).
  Status load(const std::vector<BoneSeeds>& lists);

  bool undo();  // false when there is nothing to undo
  bool redo();
  void forgetRedo();  // a step elsewhere (the labels) comes after this history's undone steps
  size_t undoCount() const { return done_.size(); }
  size_t redoCount() const { return undone_.size(); }
  std::vector<std::string> historyNames() const;  // the steps undo would revert, oldest first
  std::optional<std::string> nextUndo() const;
  std::optional<std::string> nextRedo() const;

 private:
  struct Change {
    size_t id = 0;
    std::optional<SessionSeed> before, after;  // nullopt: the seed does not exist
  };
  struct Step {
    std::string name;
    std::vector<Change> changes;
    std::vector<int64_t> slices_searched;  // newly marked as searched
  };

  // The seed the user places at a point: its voxel, slice and HU; none outside the volume.
  std::optional<CandidateSeed> placedAt(const Vec3& lps_mm) const;
  // The seed's region in its slice, pixel offsets i + j · width (connectedGroup);
  // `claimed` is growRegionInSlice's scratch, one slice of zeros, left as it came.
  std::vector<int32_t> regionOf(const CandidateSeed& seed, std::vector<RegionId>& claimed) const;
  Status checkId(size_t id) const;
  Status checkIds(const std::vector<size_t>& ids) const;
  void perform(Step step);  // applies each change's `after` and records it
  void set(size_t id, const std::optional<SessionSeed>& seed);
  void noteBone(const std::string& bone);

  const PreparedCt& ct_;
  const SegmentationParams& params_;
  std::vector<std::optional<SessionSeed>> seeds_;
  std::set<int64_t> searched_;
  std::vector<std::string> bone_order_;
  std::vector<Step> done_, undone_;
};

}  // namespace osteon::segmentation
