#include "editing/BoneEditor.h"

#include <algorithm>
#include <cassert>

namespace osteon::editing {

BoneEditor::BoneEditor(std::vector<EditedBone> bones)
    : bones_(std::move(bones)), poses_(bones_.size()), saved_poses_(poses_), locked_(bones_.size(), false) {}

const std::string& BoneEditor::name(size_t bone) const {
  assert(bone < bones_.size());
  return bones_[bone].name;
}

std::optional<size_t> BoneEditor::boneNamed(const std::string& name) const {
  for (size_t b = 0; b < bones_.size(); ++b)
    if (bones_[b].name == name) return b;
  return std::nullopt;
}

const Vec3& BoneEditor::localCentre(size_t bone) const {
  assert(bone < bones_.size());
  return bones_[bone].centre_mm;
}

Vec3 BoneEditor::centre(size_t bone) const { return pose(bone).apply(localCentre(bone)); }

const Pose& BoneEditor::pose(size_t bone) const {
  assert(bone < poses_.size());
  return poses_[bone];
}

void BoneEditor::select(std::optional<size_t> bone) {
  assert(!bone || *bone < bones_.size());
  if (bone && locked_[*bone]) bone.reset();
  selected_ = bone;
  for (EditorObserver* o : observers_) o->selectionChanged(selected_);
}

void BoneEditor::selectNext() {
  const size_t count = bones_.size();
  const size_t first = selected_ ? *selected_ + 1 : 0;
  for (size_t step = 0; step < count; ++step)
    if (!locked_[(first + step) % count]) return select((first + step) % count);
}

void BoneEditor::setLocked(size_t bone, bool locked) {
  assert(bone < bones_.size());
  if (moving_ == bone) finishMove();
  locked_[bone] = locked;
  if (locked && selected_ == bone) select(std::nullopt);
}

bool BoneEditor::locked(size_t bone) const {
  assert(bone < bones_.size());
  return locked_[bone];
}

void BoneEditor::place(const std::vector<BoneMove>& moves) {
  finishMove();
  apply(PoseCommand("", moves));
}

void BoneEditor::apply(const PoseCommand& command) {
  std::vector<size_t> moved;
  for (const BoneMove& m : command.moves()) {
    assert(m.bone < poses_.size());
    poses_[m.bone] = m.after;
    moved.push_back(m.bone);
  }
  if (!moved.empty()) notifyPoses(moved);
}

void BoneEditor::perform(const PoseCommand& command) {
  finishMove();
  apply(command);
  history_.record(command);
  notifyHistory();
}

void BoneEditor::moveSelected(const Pose& to) {  // a locked bone is never selected
  if (selected_) perform({"move " + name(*selected_), {{*selected_, poses_[*selected_], to}}});
}

void BoneEditor::resetSelected() {
  if (selected_) perform({"reset " + name(*selected_), {{*selected_, poses_[*selected_], Pose{}}}});
}

void BoneEditor::resetAll() {
  std::vector<BoneMove> moves;
  for (size_t b = 0; b < poses_.size(); ++b)
    if (!locked_[b]) moves.push_back({b, poses_[b], Pose{}});
  perform({"reset all", std::move(moves)});
}

void BoneEditor::beginMove(size_t bone) {
  assert(bone < bones_.size());
  finishMove();
  if (locked_[bone]) return;
  moving_ = bone;
  move_start_ = poses_[bone];
}

void BoneEditor::updateMove(const Pose& pose) {
  if (!moving_) return;
  poses_[*moving_] = pose;
  notifyPoses({*moving_});
}

void BoneEditor::finishMove() {
  if (!moving_) return;
  const size_t bone = *moving_;
  moving_.reset();
  history_.record({"move " + name(bone), {{bone, move_start_, poses_[bone]}}});
  notifyHistory();
}

void BoneEditor::cancelMove() {
  if (!moving_) return;
  const size_t bone = *moving_;
  moving_.reset();
  poses_[bone] = move_start_;
  notifyPoses({bone});
}

bool BoneEditor::undo() {
  finishMove();
  auto command = history_.undo();
  if (command) apply(command->inverse());
  notifyHistory();
  return command.has_value();
}

bool BoneEditor::redo() {
  finishMove();
  auto command = history_.redo();
  if (command) apply(*command);
  notifyHistory();
  return command.has_value();
}

std::vector<BonePlacement> BoneEditor::placements() const {
  std::vector<BonePlacement> placements;
  for (size_t b = 0; b < poses_.size(); ++b) placements.push_back({bones_[b].name, poses_[b]});
  return placements;
}

Status BoneEditor::applyPlacements(const std::vector<BonePlacement>& placements, const std::string& source) {
  std::vector<BoneMove> moves;
  for (size_t b = 0; b < poses_.size(); ++b) moves.push_back({b, poses_[b], Pose{}});
  for (const BonePlacement& p : placements) {
    const auto bone = boneNamed(p.name);
    if (!bone) return badInput(source + ": bone '" + p.name + "' is not in this scene");
    moves[*bone].after = p.pose;
  }
  perform({"load placements", std::move(moves)});
  return {};
}

SceneFileContents BoneEditor::sceneContents() const {
  SceneFileContents contents{placements(), {}};
  for (const Measurement& m : measurements_)
    contents.measurements.push_back({name(m.from_bone), name(m.to_bone), m.from_mm, m.to_mm, distance(m)});
  return contents;
}

void BoneEditor::markSaved() {
  saved_poses_ = poses_;
  measurements_saved_ = true;
}

Status BoneEditor::applySceneContents(const SceneFileContents& contents, const std::string& source) {
  std::vector<Measurement> measured;
  for (const PointMeasurement& m : contents.measurements) {
    const auto from = boneNamed(m.from_bone), to = boneNamed(m.to_bone);
    if (!from || !to)
      return badInput(source + ": a measurement's bone '" + (from ? m.to_bone : m.from_bone) +
                      "' is not in this scene");
    measured.push_back({*from, *to, m.from_mm, m.to_mm});
  }
  Status s = applyPlacements(contents.bones, source);
  if (!s) return s;
  measurements_ = std::move(measured);
  markSaved();
  for (EditorObserver* o : observers_) o->measurementsChanged();
  return s;
}

void BoneEditor::addMeasurement(const Measurement& measurement) {
  assert(measurement.from_bone < bones_.size() && measurement.to_bone < bones_.size());
  measurements_.push_back(measurement);
  measurements_saved_ = false;
  for (EditorObserver* o : observers_) o->measurementsChanged();
}

void BoneEditor::clearMeasurements() {
  if (measurements_.empty()) return;
  measurements_.clear();
  measurements_saved_ = false;
  for (EditorObserver* o : observers_) o->measurementsChanged();
}

bool BoneEditor::hasUnsavedMoves() const {
  if (!measurements_saved_) return true;
  for (size_t b = 0; b < poses_.size(); ++b)
    if (poses_[b].rotation != saved_poses_[b].rotation || poses_[b].translation_mm != saved_poses_[b].translation_mm)
      return true;
  return false;
}

void BoneEditor::addObserver(EditorObserver& observer) { observers_.push_back(&observer); }

void BoneEditor::removeObserver(EditorObserver& observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), &observer), observers_.end());
}

void BoneEditor::notifyPoses(const std::vector<size_t>& bones) {
  ++poses_version_;
  for (EditorObserver* o : observers_) o->posesChanged(bones);
}

void BoneEditor::notifyHistory() {
  for (EditorObserver* o : observers_) o->historyChanged();
}

}  // namespace osteon::editing
