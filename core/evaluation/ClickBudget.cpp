#include "evaluation/ClickBudget.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <set>

#include "common/DistanceTransform.h"
#include "common/FaceNeighbours.h"
#include "studio/StudioSession.h"

namespace osteon::evaluation {
namespace {

using formats::StudioAction;
using Kind = formats::StudioActionKind;

// Every session bone's Dice against the reference structure of its name, in one
// pass over the voxels; bones the reference does not name are left out.
std::map<std::string, double> diceByBone(const ReferenceCase& reference, const LabelledVolume& labels) {
  std::vector<int> reference_of(256, std::numeric_limits<int>::min());
  for (const LabelInfo& info : labels.table.labels)
    if (const auto v = reference.value.find(info.name); v != reference.value.end())
      reference_of[info.value] = v->second;
  std::vector<int64_t> ours(256, 0), both(256, 0);
  std::map<int, int64_t> theirs;
  const auto& out = labels.image.voxels;
  const auto& ref = reference.labels.voxels;
  for (size_t v = 0; v < out.size(); ++v) {
    ++ours[out[v]];
    ++theirs[ref[v]];
    both[out[v]] += reference_of[out[v]] == ref[v];
  }
  std::map<std::string, double> dice;
  for (const LabelInfo& info : labels.table.labels) {
    if (reference_of[info.value] == std::numeric_limits<int>::min()) continue;
    const int64_t sum = ours[info.value] + theirs[reference_of[info.value]];
    dice[info.name] = sum == 0 ? 0 : 2.0 * static_cast<double>(both[info.value]) / static_cast<double>(sum);
  }
  return dice;
}

// The face-connected piece of the voxels where `in` holds that `start` lies in,
// each marked in `seen` (one per voxel of `g`).
template <class In>
std::vector<int64_t> pieceFrom(const VolumeGeometry& g, int64_t start, In&& in, std::vector<uint8_t>& seen) {
  std::vector<int64_t> piece{start};
  seen[start] = 1;
  for (size_t next = 0; next < piece.size(); ++next)
    forEachFaceNeighbour(g, piece[next], [&](int64_t q, int) {
      if (!seen[q] && in(q)) seen[q] = 1, piece.push_back(q);
    });
  return piece;
}

// The largest face-connected piece of the voxels where `in` holds (the first
// found of equal ones); empty when there are none.
template <class In>
std::vector<int64_t> largestPiece(const VolumeGeometry& g, In&& in) {
  std::vector<uint8_t> seen(static_cast<size_t>(g.voxelCount()), 0);
  std::vector<int64_t> largest;
  for (int64_t start = 0; start < g.voxelCount(); ++start) {
    if (seen[start] || !in(start)) continue;
    std::vector<int64_t> piece = pieceFrom(g, start, in, seen);
    if (piece.size() > largest.size()) largest = std::move(piece);
  }
  return largest;
}

// The centre of the voxel at linear offset `v`, LPS mm.
Vec3 centreOf(const VolumeGeometry& g, int64_t v) {
  const Index3 i = g.indexOf(v);
  return g.indexToLps({static_cast<double>(i[0]), static_cast<double>(i[1]), static_cast<double>(i[2])});
}

struct Deepest {
  int64_t voxel = 0;
  double depth_mm = 0;  // to the nearest voxel centre outside the region
};

// The voxel of `region` farthest inside it.
Deepest deepestOf(const VolumeGeometry& g, const std::vector<int64_t>& region) {
  const std::vector<float> depth2 = squaredDepthInRegion(g, region);
  const size_t best = static_cast<size_t>(std::max_element(depth2.begin(), depth2.end()) - depth2.begin());
  return {region[best], std::sqrt(static_cast<double>(depth2[best]))};
}

// The first click of a bone: its first interior seed, or its label's deepest voxel.
std::optional<Vec3> firstClick(const ReferenceCase& reference, const std::string& bone, int value) {
  for (const BoneSeeds& seeds : reference.interior_seeds)
    if (seeds.name == bone && !seeds.points_lps_mm.empty()) return seeds.points_lps_mm.front();
  std::vector<int64_t> voxels;
  for (size_t v = 0; v < reference.labels.voxels.size(); ++v)
    if (reference.labels.voxels[v] == value) voxels.push_back(static_cast<int64_t>(v));
  if (voxels.empty()) return std::nullopt;
  const VolumeGeometry& g = reference.labels.geometry;
  return centreOf(g, deepestOf(g, voxels).voxel);
}

// One simulated user at work on one session.
class SimulatedUser {
 public:
  SimulatedUser(const ReferenceCase& reference, studio::StudioSession& session)
      : reference_(reference), session_(session) {}

  // The reference's bones clicked once each and segmented.
  Status start(ClickBudgetResult& result) {
    for (const auto& [name, value] : reference_.value) {
      const auto bone = reference_.is_bone.find(value);
      if (bone == reference_.is_bone.end() || !bone->second) continue;
      const std::optional<Vec3> at = firstClick(reference_, name, value);
      if (!at) continue;  // not in this scan
      bones_.push_back(name);
      perform(formats::makeAction(Kind::AddSeed, *at, 0, name));  // refused: the bone starts empty
    }
    if (bones_.empty()) return badInput(reference_.name + ": the reference labels no bone");
    if (auto said = session_.perform(formats::makeAction(Kind::Segment)); !said) return said.error();
    edited_by_hand_ = false;
    const auto dice = diceByBone(reference_, session_.labels());
    for (const std::string& bone : bones_) result.dice[bone] = {dice.count(bone) ? dice.at(bone) : 0.0};
    return {};
  }

  // The worst bone below the goal with corrections left, corrected once; false
  // when there is none.
  bool correctWorst(ClickBudgetResult& result, const ClickBudgetOptions& options) {
    const std::string* worst = nullptr;
    for (const std::string& bone : bones_) {
      const std::vector<double>& so_far = result.dice[bone];
      if (so_far.back() >= options.goal_dice || static_cast<int>(so_far.size()) > options.corrections_per_bone)
        continue;
      if (!worst || so_far.back() < result.dice[*worst].back()) worst = &bone;
    }
    if (!worst) return false;
    SimulatedCorrection c = correct(*worst);
    c.dice_before = result.dice[*worst].back();
    const auto dice = diceByBone(reference_, session_.labels());
    c.dice_after = dice.count(*worst) ? dice.at(*worst) : 0.0;
    result.dice[*worst].push_back(c.dice_after);
    result.corrections.push_back(std::move(c));
    return true;
  }

  std::map<std::string, double> finalDice() const {
    std::map<std::string, double> out;
    const auto dice = diceByBone(reference_, session_.labels());
    for (const std::string& bone : bones_) out[bone] = dice.count(bone) ? dice.at(bone) : 0.0;
    return out;
  }

 private:
  SimulatedCorrection correct(const std::string& bone) {
    SimulatedCorrection c;
    c.bone = bone;
    const VolumeGeometry& g = session_.labels().image.geometry;
    const auto& labels = session_.labels().image.voxels;
    const auto& ref = reference_.labels.voxels;
    const int truth = reference_.value.at(bone);
    const LabelInfo* mine = session_.labels().table.findByName(bone);
    const int ours = mine ? mine->value : -1;
    std::vector<int64_t> region;
    for (bool missed : {true, false}) {
      auto in = [&](int64_t v) {
        return missed ? ref[v] == truth && labels[v] != ours : labels[v] == ours && ref[v] != truth;
      };
      if (std::vector<int64_t> piece = largestPiece(g, in); piece.size() > region.size())
        region = std::move(piece), c.missed = missed;
    }
    c.region_voxels = static_cast<int64_t>(region.size());
    if (region.empty()) return c;
    const Deepest deepest = deepestOf(g, region);
    const Vec3 at = centreOf(g, deepest.voxel);
    const double min_spacing = std::min({g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2]});
    const double dab_mm = std::max(0.99 * deepest.depth_mm, 0.5 * min_spacing);  // within the region
    if (c.missed && seedMayHelp(bone, deepest.voxel)) {
      seed(c, bone, at);
    } else if (thin(deepest.depth_mm, g) && !outline_failed_.count(bone)) {
      outline(c, bone, c.missed);
    } else if (c.missed) {
      paint(c, bone, at, dab_mm);
    } else {
      wronglyLabelled(c, bone, deepest.voxel, at, dab_mm, region);
    }
    return c;
  }

  // A layer about one voxel deep, e.g. the bone's outline a voxel too far out or
  // in: no dab fixes that, its threshold or margin does.
  static bool thin(double depth_mm, const VolumeGeometry& g) {
    return depth_mm < 1.5 * std::max({g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2]});
  }

  // A seed where the CT is bone and nothing is labelled grows the bone there,
  // unless a segment would discard hand edits or seeding failed before.
  bool seedMayHelp(const std::string& bone, int64_t voxel) const {
    const auto& last = session_.lastSegmentation();
    return last && session_.ct().smoothed.voxels[voxel] >= last->bone_hu.lower && !edited_by_hand_ &&
           !seeding_failed_.count(bone) && session_.labels().image.voxels[voxel] == 0;
  }

  void seed(SimulatedCorrection& c, const std::string& bone, const Vec3& at) {
    const double before = diceOf(bone);
    const size_t steps = session_.historyNames().size();
    if (perform(c, formats::makeAction(Kind::AddSeed, at, 0, bone)) && perform(c, formats::makeAction(Kind::Segment)) &&
        diceOf(bone) > before)
      return;
    // The user sees it did not help, and takes back what it did (a segment that
    // changed nothing is no step).
    while (session_.historyNames().size() > steps) perform(c, formats::makeAction(Kind::Undo));
    seeding_failed_.insert(bone);
  }

  // The whole outline a voxel off: the bone's threshold moved as a user drags its
  // slider, watching the outline — lowered for a miss, raised for too much, by 10 %
  // of it at a time up to 30 % — and its margin, grown for a miss and shrunk for
  // too much by the grid's smallest and largest spacing. Each is previewed and
  // undone; the best kept, none when none is better.
  void outline(SimulatedCorrection& c, const std::string& bone, bool missed) {
    const auto& last = session_.lastSegmentation();
    const int now = thresholds_.count(bone) ? thresholds_.at(bone) : last ? last->bone_hu.lower : 0;
    const int step = std::max(1, std::abs(now) / 10);
    std::vector<StudioAction> tries;
    for (int k = 1; k <= 3; ++k) {
      StudioAction set = formats::makeAction(Kind::SetThreshold, {0, 0, 0}, 0, bone);
      set.lower_hu = now + (missed ? -k : k) * step;
      tries.push_back(set);
    }
    const Vec3& spacing = session_.labels().image.geometry.spacing_mm;
    for (double mm : {std::min({spacing[0], spacing[1], spacing[2]}), std::max({spacing[0], spacing[1], spacing[2]})}) {
      StudioAction margin = formats::makeAction(Kind::Margin, {0, 0, 0}, 0, bone);
      margin.margin_mm = missed ? mm : -mm;
      tries.push_back(margin);
    }
    double best_dice = diceOf(bone);
    std::optional<StudioAction> best;
    const size_t steps = session_.historyNames().size();
    for (const StudioAction& a : tries) {
      if (!perform(c, a)) continue;
      if (const double d = diceOf(bone); d > best_dice) best_dice = d, best = a;
      while (session_.historyNames().size() > steps) perform(c, formats::makeAction(Kind::Undo));
    }
    if (!best) {
      outline_failed_.insert(bone);
      return;
    }
    perform(c, *best);
    if (best->kind == Kind::SetThreshold) thresholds_[bone] = best->lower_hu;
    edited_by_hand_ = true;  // a segment would grow every bone again at the scan's thresholds
  }

  // A piece of its own that belongs to another bone is given to it; a stray
  // piece is erased with a brush as wide as it is when that touches nothing else
  // of the bone; else a dab as deep as the region: erasing, or painting the bone
  // the reference names there.
  void wronglyLabelled(SimulatedCorrection& c, const std::string& bone, int64_t voxel, const Vec3& at, double dab_mm,
                       const std::vector<int64_t>& region) {
    const std::string owner = boneNamedAt(voxel);  // the reference's bone there, when the session has it
    const bool whole_piece = pieceOf(voxel).size() == region.size();
    if (!owner.empty() && whole_piece) {
      perform(c, formats::makeAction(Kind::AssignPiece, at, 0, owner));
    } else if (!owner.empty()) {
      paint(c, owner, at, dab_mm);
    } else {
      StudioAction erase = formats::makeAction(Kind::Erase, at, whole_piece ? brushOver(region, at, dab_mm) : dab_mm);
      erase.bone = bone;
      perform(c, erase);
    }
    edited_by_hand_ = true;
  }

  // The radius of a sphere at `at` over every voxel of `piece`, when no other
  // voxel of its label lies in it; else `dab_mm`.
  double brushOver(const std::vector<int64_t>& piece, const Vec3& at, double dab_mm) const {
    const VolumeGeometry& g = session_.labels().image.geometry;
    const auto& labels = session_.labels().image.voxels;
    auto distance = [&](int64_t v) { return norm(centreOf(g, v) - at); };
    double radius = 0;
    for (int64_t v : piece) radius = std::max(radius, distance(v));
    radius += 0.5 * std::min({g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2]});
    const uint8_t label = labels[piece.front()];
    std::vector<uint8_t> in_piece(labels.size(), 0);
    for (int64_t v : piece) in_piece[v] = 1;
    for (size_t v = 0; v < labels.size(); ++v)
      if (labels[v] == label && !in_piece[v] && distance(static_cast<int64_t>(v)) <= radius) return dab_mm;
    return radius;
  }

  void paint(SimulatedCorrection& c, const std::string& bone, const Vec3& at, double dab_mm) {
    if (!session_.labels().table.findByName(bone)) perform(c, formats::makeAction(Kind::AddBone, at, 0, bone));
    perform(c, formats::makeAction(Kind::Paint, at, dab_mm, bone));
    edited_by_hand_ = true;
  }

  // The face-connected piece of the label under `voxel`.
  std::vector<int64_t> pieceOf(int64_t voxel) const {
    const auto& labels = session_.labels().image.voxels;
    std::vector<uint8_t> seen(labels.size(), 0);
    return pieceFrom(
        session_.labels().image.geometry, voxel, [&](int64_t q) { return labels[q] == labels[voxel]; }, seen);
  }

  std::string boneNamedAt(int64_t voxel) const {
    const int there = reference_.labels.voxels[voxel];
    for (const auto& [name, value] : reference_.value)
      if (value == there && session_.labels().table.findByName(name)) return name;
    return "";
  }

  double diceOf(const std::string& bone) const {
    const auto dice = diceByBone(reference_, session_.labels());
    return dice.count(bone) ? dice.at(bone) : 0.0;
  }

  bool perform(const StudioAction& action) { return static_cast<bool>(session_.perform(action)); }
  bool perform(SimulatedCorrection& c, const StudioAction& action) {
    c.actions.push_back(action);
    auto said = session_.perform(action);
    c.said.push_back(said ? *said : "refused: " + said.error().message);
    return static_cast<bool>(said);
  }

  const ReferenceCase& reference_;
  studio::StudioSession& session_;
  std::vector<std::string> bones_;
  bool edited_by_hand_ = false;  // since the last segment, which a segment would discard
  std::set<std::string> seeding_failed_, outline_failed_;
  std::map<std::string, int> thresholds_;  // those the user set, by bone
};

}  // namespace

Expected<ClickBudgetResult> runClickBudget(const ReferenceCase& reference,
                                           const segmentation::SegmentationParams& params,
                                           const ClickBudgetOptions& options, const ProgressFn& progress) {
  if (options.corrections_per_bone < 0) return badInput("the corrections per bone must be 0 or more");
  report(progress, "open the session", 0);
  auto session = studio::StudioSession::open(reference.ct, params);
  if (!session) return session.error();
  SimulatedUser user(reference, **session);
  ClickBudgetResult result;
  report(progress, "first clicks and segment", 0);
  if (Status s = user.start(result); !s) return s.error();
  const size_t most = result.dice.size() * static_cast<size_t>(options.corrections_per_bone);
  while (user.correctWorst(result, options))
    report(progress, "corrections", static_cast<double>(result.corrections.size()) / static_cast<double>(most));
  result.final_dice = user.finalDice();
  return result;
}

}  // namespace osteon::evaluation
