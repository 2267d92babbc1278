#include "scene/SceneRun.h"

#include <algorithm>
#include <cmath>

#include "common/PoseBlend.h"
#include "common/Text.h"

namespace osteon::scene {
namespace {

using formats::SceneCheckKind;
using formats::SceneStep;
using Kind = formats::SceneStepKind;

std::string mm(double v) { return formatNumber(std::round(v * 100) / 100) + " mm"; }
std::string degrees(double v) { return formatNumber(std::round(v * 100) / 100) + "°"; }

std::string pairName(const editing::BoneEditor& editor, size_t a, size_t b) {
  return editor.name(a) + "–" + editor.name(b);
}

const collision::PairProximity* findPair(const collision::ProximityReport& report, size_t a, size_t b) {
  if (a > b) std::swap(a, b);
  for (const collision::PairProximity& p : report.pairs)
    if (p.a == a && p.b == b) return &p;
  return nullptr;
}

std::string describeOverlap(const editing::BoneEditor& editor, const collision::PairProximity& p) {
  return pairName(editor, p.a, p.b) + " overlap (" + std::to_string(p.overlapping_triangles.size()) +
         " crossing triangle pairs, " + mm(p.penetration_mm) + " deep)";
}

Pose targetPose(const PlacementSets& placements, const std::string& set, const std::string& bone) {
  for (const formats::BonePlacement& p : placements.at(set))
    if (p.name == bone) return p.pose;
  return {};  // a placement that does not name a bone leaves it as segmented
}

}  // namespace

std::pair<double, double> poseDifference(const Pose& now, const Pose& target, const Vec3& local_centre) {
  const double centre = norm(now.apply(local_centre) - target.apply(local_centre));
  return {centre, rotationAngle(now.rotation * transposed(target.rotation)) * 180 / M_PI};
}

ProximityNow proximityFrom(collision::ProximityEngine& engine, const editing::BoneEditor& editor) {
  return [&engine, &editor] {
    for (size_t b = 0; b < editor.boneCount(); ++b) engine.setPose(b, editor.pose(b));
    return engine.query();
  };
}

CheckOutcome judge(const SceneStep& step, const editing::BoneEditor& editor, const ProximityNow& proximity,
                   const PlacementSets& placements) {
  const formats::SceneCheck& check = step.check;
  CheckOutcome outcome{step.number, true, ""};
  const std::string where = step.where() + ": ";
  std::vector<size_t> bones;
  for (const std::string& name : check.bones) bones.push_back(*editor.boneNamed(name));

  if (check.kind == SceneCheckKind::PoseNear) {
    if (bones.empty())
      for (const formats::BonePlacement& p : placements.at(check.target)) bones.push_back(*editor.boneNamed(p.name));
    // The message lists the bones that are not near, or every bone when all are.
    std::string near, far;
    for (size_t b : bones) {
      const auto [centre_mm, angle] =
          poseDifference(editor.pose(b), targetPose(placements, check.target, editor.name(b)), editor.localCentre(b));
      std::string& list = centre_mm <= check.within_mm && angle <= check.within_deg ? near : far;
      list += (list.empty() ? "" : "; ") + editor.name(b) + " " + mm(centre_mm) + " and " + degrees(angle) + " from '" +
              check.target + "'";
    }
    outcome.passed = far.empty();
    const std::string worst = far.empty() ? near : far;
    outcome.message =
        where + worst + " (asked within " + mm(check.within_mm) + " and " + degrees(check.within_deg) + ")";
    return outcome;
  }

  const collision::ProximityReport report = proximity();
  if (check.kind == SceneCheckKind::Distance) {
    const collision::PairProximity& p = *findPair(report, bones[0], bones[1]);
    const double d = p.overlapping() ? 0 : p.distance_mm;
    outcome.passed = d >= check.min_mm && d <= check.max_mm;
    outcome.message = where + pairName(editor, bones[0], bones[1]) + " " +
                      (p.overlapping() ? "overlap" : mm(d) + " apart") + " (asked " + mm(check.min_mm) + " … " +
                      mm(check.max_mm) + ")";
  } else if (check.kind == SceneCheckKind::CrossingPairs) {
    const collision::PairProximity& p = *findPair(report, bones[0], bones[1]);
    const double n = static_cast<double>(p.overlapping_triangles.size());
    outcome.passed = (!check.above || n > *check.above) && (!check.below || n < *check.below);
    outcome.message = where + pairName(editor, bones[0], bones[1]) + " " + formatNumber(n) +
                      " crossing triangle pairs (asked" + (check.above ? " above " + formatNumber(*check.above) : "") +
                      (check.below ? " below " + formatNumber(*check.below) : "") + ")";
  } else {
    const bool want_overlap = check.kind == SceneCheckKind::Overlap;
    std::string overlaps;
    for (const collision::PairProximity& p : report.pairs) {
      const bool named = bones.empty() || (std::min(bones[0], bones[1]) == p.a && std::max(bones[0], bones[1]) == p.b);
      if (named && p.overlapping()) overlaps += (overlaps.empty() ? "" : "; ") + describeOverlap(editor, p);
    }
    outcome.passed = want_overlap != overlaps.empty();
    const std::string what =
        bones.empty() ? std::string("no pair overlaps") : pairName(editor, bones[0], bones[1]) + " apart";
    outcome.message =
        where + (overlaps.empty() ? what : overlaps) + " (asked " + (want_overlap ? "an overlap" : "none") + ")";
  }
  return outcome;
}

std::string stepSummary(const SceneStep& step) {
  auto bones = [](const std::vector<std::string>& names, const std::string& none) {
    return names.empty() ? none : join(names, ", ");
  };
  auto over = [&] {
    return (step.seconds > 0 ? " (" + formatNumber(step.seconds) + " s)" : std::string()) +
           (step.headless_only ? " [yours: headless does it]" : "");
  };
  const std::string name = formats::sceneStepName(step.kind);
  switch (step.kind) {
    case Kind::Caption: {
      // Long captions cut at a word (never inside a UTF-8 character).
      const size_t cut = step.caption.size() > 40 ? step.caption.rfind(' ', 37) : std::string::npos;
      return "caption \"" + (cut == std::string::npos ? step.caption : step.caption.substr(0, cut) + " …") + "\"";
    }
    case Kind::View:
      return step.framing ? "view framing " + bones(step.framing->frame, "all") : "view " + step.view;
    case Kind::Screenshot:
      return "screenshot " + step.file.string();
    case Kind::Select:
      return "select " + bones(step.bones, "none");
    case Kind::Replay:
      return "replay the tracker " + formatNumber(step.seconds) + " s";
    case Kind::SavePlacements:
      return "save placements " + step.file.string();
    case Kind::Show:
    case Kind::Hide:
    case Kind::Lock:
    case Kind::Unlock:
      return name + " " + bones(step.bones, "all");
    case Kind::Highlight:
      return "highlight " + bones(step.bones, "none");
    case Kind::Names:
      return step.bones.empty() ? std::string("names ") + (step.on ? "on" : "off") : "names " + bones(step.bones, "");
    case Kind::Ruler:
      return std::string("ruler ") + (step.on ? "on" : "off");
    case Kind::Distance:
      return "distance " + bones(step.bones, "none");
    case Kind::Pose:
      return "pose " + bones(step.bones, "all") + " → " + step.placement + over();
    case Kind::Move:
      return "move " + bones(step.bones, "all") + over();
    case Kind::Rotate:
      return "rotate " + bones(step.bones, "all") + " " + formatNumber(step.degrees) + "°" + over();
    case Kind::Wait:
      return step.wait_for == formats::WaitFor::Key      ? "wait for Enter"
             : step.wait_for == formats::WaitFor::Button ? "wait for the stylus's button"
                                                         : "wait " + formatNumber(step.seconds) + " s";
    case Kind::Check: {
      const formats::SceneCheck& c = step.check;
      switch (c.kind) {
        case SceneCheckKind::Distance:
          return "check distance " + bones(c.bones, "");
        case SceneCheckKind::Overlap:
          return "check overlap " + bones(c.bones, "any pair");
        case SceneCheckKind::NoOverlap:
          return "check no overlap " + bones(c.bones, "anywhere");
        case SceneCheckKind::CrossingPairs:
          return "check crossing pairs " + bones(c.bones, "");
        case SceneCheckKind::PoseNear:
          return "check " + bones(c.bones, "every bone") + " near " + c.target;
      }
    }
  }
  return name;
}

SceneRun::SceneRun(formats::SceneScript script, PlacementSets placements, editing::BoneEditor& editor,
                   ProximityNow proximity, bool headless)
    : script_(std::move(script)),
      placements_(std::move(placements)),
      editor_(editor),
      proximity_(std::move(proximity)),
      headless_(headless) {
  const size_t n = editor_.boneCount();
  look_.visible.assign(n, true);
  look_.highlighted.assign(n, false);
  look_.named.assign(n, false);
  look_.locked.assign(n, false);
  if (!script_.start.empty()) {
    std::vector<editing::BoneMove> moves;
    for (size_t b = 0; b < n; ++b)
      moves.push_back({b, editor_.pose(b), targetPose(placements_, script_.start, editor_.name(b))});
    editor_.place(moves);
  }
}

std::vector<size_t> SceneRun::bonesOf(const SceneStep& step) const {
  std::vector<size_t> bones;
  if (step.kind == Kind::Pose && step.bones.empty()) {
    for (const formats::BonePlacement& p : placements_.at(step.placement)) bones.push_back(*editor_.boneNamed(p.name));
    return bones;
  }
  for (const std::string& name : step.bones) bones.push_back(*editor_.boneNamed(name));
  if (step.bones.empty() && step.kind != Kind::Highlight && step.kind != Kind::Distance && step.kind != Kind::Select)
    for (size_t b = 0; b < editor_.boneCount(); ++b) bones.push_back(b);
  return bones;
}

std::vector<editing::BoneMove> SceneRun::movesOf(const SceneStep& step, const std::vector<size_t>& bones) const {
  std::vector<editing::BoneMove> moves;
  for (size_t b : bones) {
    const Pose& from = editor_.pose(b);
    if (step.kind == Kind::Pose) {
      moves.push_back({b, from, targetPose(placements_, step.placement, editor_.name(b))});
    } else if (step.kind == Kind::Move) {
      moves.push_back({b, from, {from.rotation, from.translation_mm + step.vector}});
    } else {
      const Vec3 centre = step.pivot ? *step.pivot : editor_.centre(b);
      const Mat3 turn = axisAngleRotation(normalized(step.vector), step.degrees * M_PI / 180);
      moves.push_back({b, from, {turn * from.rotation, centre + turn * (from.translation_mm - centre)}});
    }
  }
  return moves;
}

void SceneRun::start() {
  ++revision_;
  const SceneStep& step = script_.steps[current_];
  snapshots_.resize(current_ + 1);
  snapshots_[current_] = {editor_.poses(), look_};
  started_ = true;
  const std::vector<size_t> bones = bonesOf(step);
  std::vector<editing::BoneMove> moves;
  if (step.headless_only && !headless_) return;  // the user's part
  switch (step.kind) {
    case Kind::Caption:
      look_.caption = step.caption;
      break;
    case Kind::View:
      look_.view = step.view;
      break;
    case Kind::Show:
    case Kind::Hide:
      for (size_t b : bones) look_.visible[b] = step.kind == Kind::Show;
      break;
    case Kind::Highlight:
      look_.highlighted.assign(editor_.boneCount(), false);
      for (size_t b : bones) look_.highlighted[b] = true;
      break;
    case Kind::Names:
      look_.named.assign(editor_.boneCount(), false);
      if (step.on)
        for (size_t b : bones) look_.named[b] = true;
      break;
    case Kind::Ruler:
      look_.ruler = step.on;
      break;
    case Kind::Distance:
      look_.distance.reset();
      if (bones.size() == 2) look_.distance = std::make_pair(bones[0], bones[1]);
      break;
    case Kind::Lock:
    case Kind::Unlock:
      for (size_t b : bones) {
        look_.locked[b] = step.kind == Kind::Lock;
        editor_.setLocked(b, look_.locked[b]);
      }
      break;
    case Kind::Pose:
    case Kind::Move:
    case Kind::Rotate:
      moves = movesOf(step, bones);
      break;
    case Kind::Wait:
      holding_ = !headless_ && step.wait_for != formats::WaitFor::Time;
      break;
    case Kind::Check:
      judgeCurrent();
      break;
    case Kind::Screenshot:
    case Kind::Replay:
    case Kind::SavePlacements:
      driver_step_ = true;
      break;
    case Kind::Select:
      editor_.select(bones.empty() ? std::nullopt : std::optional<size_t>(bones.front()));
      break;
  }
  if (!moves.empty()) {
    if (headless_ || step.seconds <= 0)
      editor_.place(moves);
    else
      animation_ = Animation{moves, step.seconds, 0};
  }
}

void SceneRun::judgeCurrent() {
  ++revision_;
  const SceneStep& step = script_.steps[current_];
  const CheckOutcome outcome = judge(step, editor_, proximity_, placements_);
  outcomes_[step.number] = outcome;
  holding_ = !headless_ && !outcome.passed;
}

void SceneRun::finishStep() {
  ++revision_;
  animation_.reset();
  holding_ = false;
  started_ = false;
  waited_ = 0;
  ++current_;
}

bool SceneRun::update(double seconds) {
  bool changed = false;
  while (!finished() && !driver_step_) {
    if (!started_) {
      start();
      changed = true;
    }
    if (driver_step_ || holding_) return changed;
    const SceneStep& step = script_.steps[current_];
    if (animation_) {
      animation_->elapsed += seconds;
      seconds = 0;
      const double t = smoothStep(animation_->elapsed / animation_->seconds);
      std::vector<editing::BoneMove> now = animation_->moves;
      for (editing::BoneMove& m : now) m.after = blendPoses(m.before, m.after, t);
      editor_.place(now);
      changed = true;
      if (animation_->elapsed < animation_->seconds) return changed;
    } else if (step.kind == Kind::Wait && !headless_) {
      waited_ += seconds;
      seconds = 0;
      if (waited_ < step.seconds) return changed;
    }
    finishStep();
    changed = true;
  }
  return changed;
}

void SceneRun::press(formats::WaitFor what) {
  if (finished() || !started_) return;
  const SceneStep& step = script_.steps[current_];
  if (animation_) {
    editor_.place(animation_->moves);
    return finishStep();
  }
  if (step.kind == Kind::Check && holding_) {
    judgeCurrent();
    if (!holding_) finishStep();
    return;
  }
  // A key ends any wait (a desktop has no stylus); the stylus's button ends its own
  // and a timed wait.
  if (step.kind == Kind::Wait && (what == formats::WaitFor::Key || step.wait_for != formats::WaitFor::Key))
    finishStep();
}

void SceneRun::back() {
  if (snapshots_.empty()) return;
  // The last wait for the user before the current step, or the beginning.
  size_t to = 0;
  for (size_t t = std::min(current_, snapshots_.size()); t-- > 0;) {
    const SceneStep& s = script_.steps[t];
    if (s.kind == Kind::Wait && s.wait_for != formats::WaitFor::Time) {
      to = t;
      break;
    }
  }
  restore(snapshots_[to]);
  current_ = to;
  started_ = holding_ = false;
  animation_.reset();
  driver_step_ = false;
  waited_ = 0;
}

void SceneRun::restore(const Snapshot& snapshot) {
  ++revision_;
  std::vector<editing::BoneMove> moves;
  for (size_t b = 0; b < snapshot.poses.size(); ++b) moves.push_back({b, editor_.pose(b), snapshot.poses[b]});
  editor_.place(moves);
  look_ = snapshot.look;
  for (size_t b = 0; b < look_.locked.size(); ++b) editor_.setLocked(b, look_.locked[b]);
}

std::vector<CheckOutcome> SceneRun::failures() const {
  std::vector<CheckOutcome> failed;
  for (const auto& [number, outcome] : outcomes_)
    if (!outcome.passed) failed.push_back(outcome);
  return failed;
}

}  // namespace osteon::scene
