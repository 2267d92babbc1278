#include "segmentation/SeedSession.h"

#include <algorithm>
#include <cmath>

#include "segmentation/RegionGrowing.h"

namespace osteon::segmentation {
namespace {

std::string seedCount(size_t n) { return std::to_string(n) + (n == 1 ? " seed" : " seeds"); }

}  // namespace

Expected<std::vector<size_t>> SeedSession::candidatesInSlice(int64_t k) {
  const int64_t slices = ct_.smoothed.geometry.size[2];
  if (k < 0 || k >= slices)
    return badInput("slice " + std::to_string(k) + " is outside the volume (0.." + std::to_string(slices - 1) + ")");
  if (searched_.insert(k).second)
    for (const CandidateSeed& c : findSeedsInSlice(ct_.smoothed, ct_.body ? &*ct_.body : nullptr, k, params_))
      seeds_.push_back(SessionSeed{c, SeedState::Candidate, {}, false});
  std::vector<size_t> ids;
  for (size_t id = 0; id < seeds_.size(); ++id)
    if (seeds_[id] && !seeds_[id]->placed_by_user && seeds_[id]->seed.slice == k) ids.push_back(id);
  return ids;
}

Status SeedSession::checkId(size_t id) const {
  if (id >= seeds_.size()) return badInput("no seed with id " + std::to_string(id));
  if (!seeds_[id]) return badInput("seed " + std::to_string(id) + " was deleted");
  return {};
}

Status SeedSession::checkIds(const std::vector<size_t>& ids) const {
  for (size_t id : ids)
    if (Status s = checkId(id); !s) return s;
  return {};
}

Expected<SessionSeed> SeedSession::seed(size_t id) const {
  if (Status s = checkId(id); !s) return s.error();
  return *seeds_[id];
}

std::vector<size_t> SeedSession::ids() const {
  std::vector<size_t> ids;
  for (size_t id = 0; id < seeds_.size(); ++id)
    if (seeds_[id]) ids.push_back(id);
  return ids;
}

void SeedSession::set(size_t id, const std::optional<SessionSeed>& seed) {
  if (id >= seeds_.size()) seeds_.resize(id + 1);
  seeds_[id] = seed;
}

void SeedSession::noteBone(const std::string& bone) {
  if (std::find(bone_order_.begin(), bone_order_.end(), bone) == bone_order_.end()) bone_order_.push_back(bone);
}

void SeedSession::perform(Step step) {
  for (const Change& c : step.changes) set(c.id, c.after);
  for (int64_t k : step.slices_searched) searched_.insert(k);
  if (step.changes.empty() && step.slices_searched.empty()) return;
  done_.push_back(std::move(step));
  undone_.clear();
}

size_t SeedSession::addCandidates(const std::vector<CandidateSeed>& candidates) {
  Step step;
  std::set<int64_t> fresh;
  for (int64_t k = 0; k < ct_.smoothed.geometry.size[2]; ++k)
    if (!searched_.count(k)) fresh.insert(k);
  size_t next = seeds_.size();
  for (const CandidateSeed& c : candidates)
    if (fresh.count(c.slice))
      step.changes.push_back({next++, std::nullopt, SessionSeed{c, SeedState::Candidate, {}, false}});
  step.slices_searched.assign(fresh.begin(), fresh.end());
  const size_t added = step.changes.size();
  step.name = "find seeds: " + std::to_string(added) + (added == 1 ? " candidate" : " candidates");
  perform(std::move(step));
  return added;
}

std::optional<CandidateSeed> SeedSession::placedAt(const Vec3& lps_mm) const {
  const VolumeGeometry& g = ct_.smoothed.geometry;
  const Index3 v = nearestVoxel(g, lps_mm);
  if (!g.contains(v)) return std::nullopt;
  CandidateSeed placed;
  placed.slice = v[2];
  placed.voxel = v;
  placed.lps_mm = lps_mm;
  placed.mean_hu = ct_.smoothed.at(v[0], v[1], v[2]);
  return placed;
}

Expected<size_t> SeedSession::addSeed(const Vec3& lps_mm, const std::string& bone) {
  if (bone.empty()) return badInput("a seed must be assigned to a named bone");
  const auto placed = placedAt(lps_mm);
  if (!placed) return badInput("the seed lies outside the volume");
  const size_t id = seeds_.size();
  noteBone(bone);
  perform({"add a seed to " + bone, {{id, std::nullopt, SessionSeed{*placed, SeedState::Accepted, bone, true}}}, {}});
  return id;
}

Status SeedSession::accept(const std::vector<size_t>& ids, const std::string& bone) {
  if (Status s = checkIds(ids); !s) return s;
  if (bone.empty()) return badInput("a seed must be assigned to a named bone");
  Step step{"accept " + seedCount(ids.size()) + " into " + bone, {}, {}};
  for (size_t id : ids) {
    SessionSeed after = *seeds_[id];
    after.state = SeedState::Accepted;
    after.bone = bone;
    step.changes.push_back({id, seeds_[id], after});
  }
  noteBone(bone);
  perform(std::move(step));
  return {};
}

Status SeedSession::discard(const std::vector<size_t>& ids) {
  if (Status s = checkIds(ids); !s) return s;
  Step step{"discard " + seedCount(ids.size()), {}, {}};
  for (size_t id : ids) {
    SessionSeed after = *seeds_[id];
    after.state = SeedState::Discarded;
    after.bone.clear();
    step.changes.push_back({id, seeds_[id], after});
  }
  perform(std::move(step));
  return {};
}

Status SeedSession::move(size_t id, const Vec3& lps_mm) {
  if (Status s = checkId(id); !s) return s;
  const auto placed = placedAt(lps_mm);
  if (!placed) return badInput("the seed would lie outside the volume");
  SessionSeed after = *seeds_[id];
  after.seed.lps_mm = placed->lps_mm;
  after.seed.voxel = placed->voxel;
  after.seed.slice = placed->slice;
  perform({"move a seed", {{id, seeds_[id], after}}, {}});
  return {};
}

Status SeedSession::remove(const std::vector<size_t>& ids) {
  if (Status s = checkIds(ids); !s) return s;
  Step step{"delete " + seedCount(ids.size()), {}, {}};
  for (size_t id : ids) step.changes.push_back({id, seeds_[id], std::nullopt});
  perform(std::move(step));
  return {};
}

std::vector<size_t> SeedSession::near(const Vec3& lps_mm, double radius_mm, std::optional<SeedState> only) const {
  std::vector<size_t> found;
  for (size_t id = 0; id < seeds_.size(); ++id)
    if (seeds_[id] && (!only || seeds_[id]->state == *only) && norm(seeds_[id]->seed.lps_mm - lps_mm) <= radius_mm)
      found.push_back(id);
  return found;
}

std::optional<size_t> SeedSession::nearest(const Vec3& lps_mm, double radius_mm) const {
  std::optional<size_t> best;
  double best_mm = radius_mm;
  for (size_t id = 0; id < seeds_.size(); ++id) {
    if (!seeds_[id]) continue;
    const double d = norm(seeds_[id]->seed.lps_mm - lps_mm);
    if (d <= best_mm) best_mm = d, best = id;
  }
  return best;
}

std::vector<size_t> SeedSession::inBox(const Vec3& lo, const Vec3& hi, std::optional<SeedState> only) const {
  std::vector<size_t> found;
  for (size_t id = 0; id < seeds_.size(); ++id) {
    if (!seeds_[id] || (only && seeds_[id]->state != *only)) continue;
    const Vec3& p = seeds_[id]->seed.lps_mm;
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && p[a] >= std::min(lo[a], hi[a]) && p[a] <= std::max(lo[a], hi[a]);
    if (inside) found.push_back(id);
  }
  return found;
}

std::vector<size_t> SeedSession::inSlice(int64_t k, std::optional<SeedState> only) const {
  std::vector<size_t> found;
  for (size_t id = 0; id < seeds_.size(); ++id)
    if (seeds_[id] && seeds_[id]->seed.slice == k && (!only || seeds_[id]->state == *only)) found.push_back(id);
  return found;
}

std::vector<int32_t> SeedSession::regionOf(const CandidateSeed& seed, std::vector<RegionId>& claimed) const {
  const VolumeGeometry& g = ct_.smoothed.geometry;
  const int64_t width = g.size[0], pixels = width * g.size[1];
  const SliceInputs slice{ct_.smoothed.voxels.data() + seed.slice * pixels,
                          ct_.body ? ct_.body->voxels.data() + seed.slice * pixels : nullptr, width, g.size[1]};
  const auto p = static_cast<int32_t>(seed.voxel[0] + seed.voxel[1] * width);
  std::vector<int32_t> region = growRegionInSlice(slice, claimed.data(), p, params_.cortical_hu, 1);
  for (int32_t q : region) claimed[static_cast<size_t>(q)] = 0;  // clear again for the next region
  if (region.empty()) region.push_back(p);                       // a seed the user placed off the cortex: its own pixel
  return region;
}

std::vector<size_t> SeedSession::connectedGroup(size_t id) const {
  if (!checkId(id)) return {};
  const VolumeGeometry& g = ct_.smoothed.geometry;
  std::map<int64_t, std::vector<size_t>> by_slice;
  for (size_t n = 0; n < seeds_.size(); ++n)
    if (seeds_[n]) by_slice[seeds_[n]->seed.slice].push_back(n);
  const auto pixels = static_cast<size_t>(g.size[0] * g.size[1]);
  std::vector<RegionId> claimed(pixels, 0);        // growRegionInSlice's scratch, all 0 between regions
  std::map<size_t, std::vector<int32_t>> regions;  // grown once per seed reached
  auto region = [&](size_t n) -> const std::vector<int32_t>& {
    auto found = regions.find(n);
    if (found == regions.end()) found = regions.emplace(n, regionOf(seeds_[n]->seed, claimed)).first;
    return found->second;
  };
  std::vector<uint8_t> mask(pixels, 0);
  std::set<size_t> group{id};
  std::vector<size_t> frontier{id};
  while (!frontier.empty()) {
    const size_t from = frontier.back();
    frontier.pop_back();
    for (int32_t p : region(from)) mask[static_cast<size_t>(p)] = 1;
    const int64_t k = seeds_[from]->seed.slice;
    for (int64_t next : {k - 1, k + 1}) {
      const auto slice = by_slice.find(next);
      if (slice == by_slice.end()) continue;
      for (size_t to : slice->second) {
        if (group.count(to)) continue;
        const std::vector<int32_t>& theirs = region(to);
        if (std::none_of(theirs.begin(), theirs.end(), [&](int32_t p) { return mask[static_cast<size_t>(p)] != 0; }))
          continue;
        group.insert(to);
        frontier.push_back(to);
      }
    }
    for (int32_t p : region(from)) mask[static_cast<size_t>(p)] = 0;
  }
  // The chain went through every seed; the group is the first and its candidates.
  std::vector<size_t> ids;
  for (size_t n : group)
    if (n == id || seeds_[n]->state == SeedState::Candidate) ids.push_back(n);
  return ids;
}

std::vector<BoneSeeds> SeedSession::acceptedBones() const {
  std::vector<BoneSeeds> bones;
  for (const std::string& name : bone_order_) {
    BoneSeeds b;
    b.name = name;
    for (const auto& s : seeds_)
      if (s && s->state == SeedState::Accepted && s->bone == name) b.points_lps_mm.push_back(s->seed.lps_mm);
    if (!b.points_lps_mm.empty()) bones.push_back(std::move(b));
  }
  return bones;
}

std::vector<BoneSeeds> SeedSession::allAsLists() const {
  std::vector<BoneSeeds> lists = acceptedBones();
  for (BoneSeeds& l : lists) l.states.assign(l.points_lps_mm.size(), SeedState::Accepted);
  for (const auto& [state, name] :
       {std::pair{SeedState::Candidate, "candidates"}, std::pair{SeedState::Discarded, "discarded"}}) {
    BoneSeeds list{name, {}, std::nullopt, {}};
    for (const auto& s : seeds_)
      if (s && s->state == state) list.points_lps_mm.push_back(s->seed.lps_mm), list.states.push_back(state);
    if (!list.points_lps_mm.empty()) lists.push_back(std::move(list));
  }
  return lists;
}

Status SeedSession::load(const std::vector<BoneSeeds>& lists) {
  Step step{"open seeds", {}, {}};
  size_t next = seeds_.size();
  for (const BoneSeeds& list : lists)
    for (size_t p = 0; p < list.points_lps_mm.size(); ++p) {
      const SeedState state = list.states.empty() ? SeedState::Accepted : list.states[p];
      const auto placed = placedAt(list.points_lps_mm[p]);
      if (!placed) return badInput("seed " + std::to_string(p + 1) + " of '" + list.name + "' lies outside the volume");
      step.changes.push_back(
          {next++, std::nullopt, SessionSeed{*placed, state, state == SeedState::Accepted ? list.name : "", false}});
    }
  for (const BoneSeeds& list : lists)
    if (list.states.empty() || std::count(list.states.begin(), list.states.end(), SeedState::Accepted))
      noteBone(list.name);
  step.name = "open " + seedCount(step.changes.size());
  perform(std::move(step));
  return {};
}

bool SeedSession::undo() {
  if (done_.empty()) return false;
  const Step& step = done_.back();
  for (auto c = step.changes.rbegin(); c != step.changes.rend(); ++c) set(c->id, c->before);
  for (int64_t k : step.slices_searched) searched_.erase(k);
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  return true;
}

bool SeedSession::redo() {
  if (undone_.empty()) return false;
  const Step& step = undone_.back();
  for (const Change& c : step.changes) set(c.id, c.after);
  for (int64_t k : step.slices_searched) searched_.insert(k);
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  return true;
}

void SeedSession::forgetRedo() { undone_.clear(); }

std::vector<std::string> SeedSession::historyNames() const {
  std::vector<std::string> names;
  for (const Step& s : done_) names.push_back(s.name);
  return names;
}

std::optional<std::string> SeedSession::nextUndo() const {
  return done_.empty() ? std::nullopt : std::optional<std::string>(done_.back().name);
}

std::optional<std::string> SeedSession::nextRedo() const {
  return undone_.empty() ? std::nullopt : std::optional<std::string>(undone_.back().name);
}

}  // namespace osteon::segmentation
