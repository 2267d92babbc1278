#include "studio/StudioSession.h"

#include <algorithm>

#include "detail/SessionActions.h"

namespace osteon::studio {
namespace {

using formats::StudioAction;

// The thresholds the seed search runs at: as a segmentation starts (the scan's
// own with ThresholdMode::Scan, else the configured ones).
segmentation::SegmentationParams searchParams(const segmentation::PreparedCt& ct,
                                              const segmentation::SegmentationParams& params) {
  return params.thresholds == segmentation::ThresholdMode::Scan && ct.thresholds
             ? segmentation::withScanThresholds(ct, params)
             : params;
}

}  // namespace

formats::CtFingerprint fingerprintOf(const CtVolume& ct, const std::filesystem::path& path) {
  uint64_t hash = 14695981039346656037ull;  // FNV-1a offset basis
  for (int16_t v : ct.voxels)
    for (int byte = 0; byte < 2; ++byte) {
      hash ^= static_cast<uint8_t>(static_cast<uint16_t>(v) >> (8 * byte));
      hash *= 1099511628211ull;  // FNV prime
    }
  return {path, ct.geometry.size, ct.geometry.spacing_mm, ct.geometry.origin_lps_mm, hash};
}

Status checkSameCt(const formats::CtFingerprint& saved, const formats::CtFingerprint& now,
                   const std::filesystem::path& session_file) {
  const std::string what = session_file.string() + ": its CT " + saved.path.string();
  if (saved.size != now.size) return badInput(what + " is not the CT given: another grid size");
  if (norm(saved.spacing_mm - now.spacing_mm) > 1e-6 || norm(saved.origin_lps_mm - now.origin_lps_mm) > 1e-6)
    return badInput(what + " is not the CT given: another spacing or origin");
  if (saved.checksum != now.checksum)
    return badInput(what + " has changed since the session was saved (its voxels differ)");
  return {};
}

Expected<std::unique_ptr<StudioSession>> StudioSession::open(const CtVolume& ct,
                                                             const segmentation::SegmentationParams& params,
                                                             std::optional<formats::CtFingerprint> fingerprint,
                                                             const ProgressFn& progress) {
  auto prepared = segmentation::prepareCt(ct, params, progress);
  if (!prepared) return prepared.error();
  std::unique_ptr<StudioSession> session(new StudioSession(std::move(*prepared), params));
  session->fingerprint_ = fingerprint ? std::move(*fingerprint) : fingerprintOf(ct, {});
  return session;
}

Status StudioSession::saveSession(const std::filesystem::path& path,
                                  std::optional<formats::StudioViewState> view) const {
  return formats::writeStudioSession(sessionFile(std::move(view)), path);
}

StudioSession::StudioSession(segmentation::PreparedCt ct, const segmentation::SegmentationParams& params)
    : ct_(std::move(ct)), params_(params), labels_(LabelledVolume{LabelImage(ct_.smoothed.geometry, 0), {}}) {
  search_params_ = searchParams(ct_, params_);
  seeds_ = std::make_unique<segmentation::SeedSession>(ct_, search_params_);
}

void StudioSession::noteStep(Kind kind, size_t before) {
  const size_t now = kind == Kind::Seeds ? seeds_->undoCount() : labels_.undoCount();
  if (now <= before) return;
  done_.push_back(kind);
  undone_.clear();
  seeds_->forgetRedo();
  labels_.forgetRedo();
}

bool StudioSession::undo() { return moveStep(done_, undone_, true); }

bool StudioSession::redo() { return moveStep(undone_, done_, false); }

bool StudioSession::moveStep(std::vector<Kind>& from, std::vector<Kind>& to, bool undoing) {
  if (from.empty()) return false;
  const Kind kind = from.back();
  const bool moved =
      kind == Kind::Seeds ? (undoing ? seeds_->undo() : seeds_->redo()) : (undoing ? labels_.undo() : labels_.redo());
  if (!moved) return false;
  from.pop_back();
  to.push_back(kind);
  return true;
}

std::vector<std::string> StudioSession::historyNames() const {
  const std::vector<std::string> seeds = seeds_->historyNames(), labels = labels_.historyNames();
  std::vector<std::string> names;
  size_t s = 0, l = 0;
  for (Kind k : done_) names.push_back(k == Kind::Seeds ? seeds.at(s++) : labels.at(l++));
  return names;
}

std::optional<std::string> StudioSession::onlyBoneChangedSinceSegment() const {
  if (!last_segmentation_ || labels_.version() != segmented_version_) return std::nullopt;
  const std::vector<BoneSeeds> now = seeds_->acceptedBones();
  if (now.size() != segmented_from_.size()) return std::nullopt;
  std::optional<std::string> changed;
  for (const BoneSeeds& bone : now) {
    const auto before = std::find_if(segmented_from_.begin(), segmented_from_.end(),
                                     [&](const BoneSeeds& b) { return b.name == bone.name; });
    if (before == segmented_from_.end() || !labels_.labels().table.findByName(bone.name)) return std::nullopt;
    if (before->points_lps_mm == bone.points_lps_mm) continue;
    if (changed) return std::nullopt;  // two bones: the whole pipeline
    changed = bone.name;
  }
  return changed;
}

Expected<std::vector<uint8_t>> StudioSession::growAlone(const std::string& bone,
                                                        const segmentation::SegmentationParams& params,
                                                        const ProgressFn& progress) const {
  std::vector<BoneSeeds> own;
  for (const BoneSeeds& b : seeds_->acceptedBones())
    if (b.name == bone) own.push_back(b);
  if (own.empty()) return badInput("bone '" + bone + "' has no accepted seeds to grow from");
  auto grown = segmentation::segmentFromSeeds(ct_, own, params, progress);
  if (!grown) return grown.error();
  std::vector<uint8_t> inside = std::move(grown->labels.image.voxels);  // the one bone's label: any non-zero
  for (uint8_t& v : inside) v = v != 0;
  return inside;
}

void StudioSession::noteSegmented() {
  segmented_from_ = seeds_->acceptedBones();
  segmented_version_ = labels_.version();
}

Expected<std::string> StudioSession::perform(const StudioAction& action, const ProgressFn& progress) {
  auto said = SessionActions::run(*this, action, progress);
  if (said && !formats::isSaveAction(action.kind)) log_.push_back(action);
  return said;
}

Expected<std::string> StudioSession::regrowAtThreshold(const StudioAction& a, const ProgressFn& progress) {
  if (!labels_.labels().table.findByName(a.bone))
    return badInput("no bone named '" + a.bone + "' in the labels: segment first");
  segmentation::SegmentationParams p = params_;
  p.thresholds = segmentation::ThresholdMode::Fixed;  // this bone's own, as the user set it
  p.bone_hu.lower = a.lower_hu;
  p.cortical_hu.lower = std::max(p.cortical_hu.lower, a.lower_hu);
  const size_t labels_before = labels_.undoCount();
  auto inside = growAlone(a.bone, p, progress);
  if (!inside) return inside.error();
  return labelStepSaid(
      labels_.replaceBone(a.bone, *inside, "threshold " + a.bone + " at " + std::to_string(a.lower_hu) + " HU"),
      labels_before);
}

Expected<std::string> StudioSession::labelStepSaid(Expected<labelling::EditSummary> edit, size_t labels_before) {
  if (!edit) return edit.error();
  noteStep(Kind::Labels, labels_before);
  return edit->name;
}

// Segment: the pipeline with the accepted seeds; when one bone's seeds changed
// since the last segmentation, that bone alone (unless `full`).
Expected<std::string> StudioSession::segment(const StudioAction& a, const ProgressFn& progress) {
  const size_t labels_before = labels_.undoCount();
  auto labelStep = [&](Expected<labelling::EditSummary> s) { return labelStepSaid(std::move(s), labels_before); };
  if (const auto bone = a.full ? std::nullopt : onlyBoneChangedSinceSegment()) {
    // Only what the change needs: that bone grown again at the thresholds the
    // segmentation used, among the others as they are.
    segmentation::SegmentationParams p = params_;
    p.thresholds = segmentation::ThresholdMode::Fixed;
    p.bone_hu = last_segmentation_->bone_hu;
    p.cortical_hu = last_segmentation_->cortical_hu;
    auto inside = growAlone(*bone, p, progress);
    if (!inside) return inside.error();
    const size_t others = labels_.labels().table.labels.size() - 1;
    auto replaced = labels_.replaceBone(*bone, *inside,
                                        "segment: " + *bone + " grown again, the other " + std::to_string(others) +
                                            (others == 1 ? " bone" : " bones") + " as they were");
    if (!replaced) return replaced.error();
    const uint8_t value = labels_.labels().table.findByName(*bone)->value;
    const auto& voxels = labels_.labels().image.voxels;
    const VolumeGeometry& g = labels_.labels().image.geometry;
    for (segmentation::BoneSummary& summary : last_segmentation_->bones)
      if (summary.name == *bone) {
        summary.voxels = std::count(voxels.begin(), voxels.end(), value);
        summary.volume_ml = static_cast<double>(summary.voxels) * g.voxelVolumeMm3() / 1000;
      }
    auto said = labelStep(std::move(replaced));
    if (said) noteSegmented();
    return said;
  }
  auto result = segmentation::segmentFromSeeds(ct_, seeds_->acceptedBones(), params_, progress);
  if (!result) return result.error();
  const size_t bones = result->labels.table.labels.size();
  auto replaced = labels_.replaceAll(std::move(result->labels),
                                     "segment: " + std::to_string(bones) + (bones == 1 ? " bone" : " bones"));
  result->labels = LabelledVolume{};  // the editor holds them
  last_segmentation_ = std::move(*result);
  auto said = labelStep(std::move(replaced));
  if (said) noteSegmented();
  return said;
}

// The segmentation repeated with the thresholds and the seeds moved
// (BoundaryConfidence.h), against the labels as they are: no undo step, as it
// changes nothing.
Expected<std::string> StudioSession::computeConfidence(const ProgressFn& progress) {
  if (!last_segmentation_ || labels_.version() != segmented_version_)
    return badInput("confidence needs the labels as a segment left them: segment first");
  segmentation::SegmentationResult base = *last_segmentation_;
  base.labels = labels_.labels();
  confidence_ = segmentation::boundaryConfidence(ct_, seeds_->acceptedBones(), params_, base, progress);
  confidence_version_ = labels_.version();
  const auto lowest = std::min_element(confidence_->bones.begin(), confidence_->bones.end(),
                                       [](const auto& a, const auto& b) { return a.score < b.score; });
  if (lowest == confidence_->bones.end()) return std::string("confidence: no bones");
  char score[16];
  std::snprintf(score, sizeof score, "%.2f", lowest->score);
  return "confidence of " + std::to_string(confidence_->bones.size()) + " bones from " +
         std::to_string(confidence_->runs) + " runs: the lowest " + lowest->name + " " + score;
}

Status runStudioScript(StudioSession& session, const std::vector<formats::StudioAction>& actions,
                       const std::string& script_name, const std::function<void(const std::string&)>& said,
                       const ProgressFn& progress, const StudioScriptHooks& hooks) {
  for (size_t n = 0; n < actions.size(); ++n) {
    const std::string step = stepName(n, actions[n]);
    auto summary = hooks.perform ? hooks.perform(actions[n]) : session.perform(actions[n], progress);
    if (!summary) return Error{summary.error().kind, script_name + ": " + step + ": " + summary.error().message};
    if (said) said(step + ": " + *summary);
    if (hooks.after_step)
      if (Status s = hooks.after_step(); !s) return s;
  }
  return {};
}

std::string stepName(size_t n, const formats::StudioAction& action) {
  return "step " + std::to_string(n + 1) + " (" + formats::actionName(action.kind) + ")";
}

}  // namespace osteon::studio
