#include "StudioController.h"

#include <algorithm>
#include <chrono>

#include "common/WorkFolder.h"

namespace osteon::studio_app {
namespace {

using formats::StudioActionKind;

bool runsLong(StudioActionKind kind) { return formats::studioActionRow(kind).has(formats::kRunsLong); }

bool changesLabels(StudioActionKind kind) { return formats::studioActionRow(kind).has(formats::kChangesLabels); }

// The bone the user last gave seeds or voxels to, so that a reopened session goes on with it.
std::optional<std::string> lastBoneWorkedOn(const std::vector<formats::StudioAction>& log) {
  for (auto a = log.rbegin(); a != log.rend(); ++a)
    if (formats::studioActionRow(a->kind).has(formats::kGivesABone)) return a->bone;
  return std::nullopt;
}

}  // namespace

std::map<std::string, BrushSettings::Mask> BrushSettings::initialMasks() {
  std::map<std::string, Mask> masks;
  for (const labelling::BrushMaskRow& row : labelling::brushMaskRows()) masks[row.key] = {false, row.initial};
  return masks;
}

labelling::BrushMaskUses BrushSettings::masksOn() const {
  labelling::BrushMaskUses on;
  for (const auto& [key, mask] : masks)
    if (mask.on) on[key] = mask.range;
  return on;
}

StudioFiles studioFilesBeside(const std::filesystem::path& input) {
  std::filesystem::path base = input;
  if (base.has_filename() && base.filename() != "." && !std::filesystem::is_directory(base)) {
    std::string name = base.filename().string();
    for (const char* ext : {".nii.gz", ".nrrd", ".nhdr", ".nii", ".mha", ".mhd"})
      if (name.size() > std::string(ext).size() &&
          name.compare(name.size() - std::string(ext).size(), std::string::npos, ext) == 0) {
        name.resize(name.size() - std::string(ext).size());
        break;
      }
    base = base.parent_path() / name;
  } else {
    base = std::filesystem::path(input.string().substr(0, input.string().find_last_not_of('/') + 1));
  }
  return {base.string() + ".seg.nrrd", base.string() + ".mrk.json", base.string() + ".session.json"};
}

StudioController::StudioController(studio::StudioSession& session, StudioView& view, StudioFiles files)
    : session_(session), view_(view), files_(std::move(files)) {
  if (auto bone = lastBoneWorkedOn(session.log())) current_bone_ = *bone;
}

bool StudioController::labelsUnsaved() const {
  return !session_.labels().table.labels.empty() && session_.labelsVersion() != saved_labels_version_;
}

StudioController::~StudioController() {
  cancel_requested_ = true;
  if (worker_.joinable()) worker_.join();
}

std::vector<std::string> StudioController::boneNames() const {
  std::vector<std::string> names;
  auto note = [&](const std::string& name) {
    if (!name.empty() && std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  if (busy_) return {current_bone_};
  for (const BoneSeeds& bone : session_.seeds().acceptedBones()) note(bone.name);
  for (const LabelInfo& label : session_.labels().table.labels) note(label.name);
  note(current_bone_);
  return names;
}

WorkProgress StudioController::progress() const {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  return progress_;
}

void StudioController::request(const formats::StudioAction& action) {
  if (busy_) {
    status_ = std::string("busy: ") + progress().action + " is running (Esc or Cancel stops it)";
    return;
  }
  const std::string name = formats::actionName(action.kind);
  if (formats::isViewAction(action.kind)) {
    auto said = view_.perform(action, session_);
    status_ = said ? *said : name + ": " + said.error().message;
    slices_changed_ = true;
    return;
  }
  if (runsLong(action.kind)) return runOnWorker(action, name);
  if ((action.kind == StudioActionKind::Paint || action.kind == StudioActionKind::AssignPiece) &&
      !session_.labels().table.findByName(action.bone)) {
    // Painting a bone that has no labels yet, or giving it a piece, makes it first (a step of its own).
    formats::StudioAction add = formats::makeAction(StudioActionKind::AddBone);
    add.bone = action.bone;
    auto added = session_.perform(add);
    if (!added) return finish(add, added);
  }
  finish(action, session_.perform(action));
}

void StudioController::runOnWorker(const formats::StudioAction& action, const std::string& name) {
  if (worker_.joinable()) worker_.join();
  running_ = action;
  {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    progress_ = {name, "starting", 0, 0};
  }
  cancel_requested_ = false;
  done_ = false;
  busy_ = true;
  status_ = name + "…";
  worker_ = std::thread([this, action] {
    const auto start = std::chrono::steady_clock::now();
    const ProgressFn progress = [this, start](std::string_view stage, double fraction) {
      {
        std::lock_guard<std::mutex> lock(progress_mutex_);
        progress_.stage = std::string(stage);
        progress_.fraction = fraction;
        progress_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
      if (cancel_requested_) throw Cancelled();
    };
    Expected<std::string> said = std::string();
    try {
      said = session_.perform(action, progress);
    } catch (const Cancelled&) {
      said = Error{ErrorKind::BadInput, "cancelled; nothing changed"};
    } catch (const std::exception& e) {
      said = internalError(e.what());
    }
    result_ = std::move(said);
    done_ = true;
  });
}

void StudioController::poll() {
  if (!busy_ || !done_) return;
  worker_.join();
  busy_ = false;
  Expected<std::string> said = std::move(*result_);
  result_.reset();
  finish(running_, said);
}

void StudioController::finish(const formats::StudioAction& action, const Expected<std::string>& said) {
  const std::string name = formats::actionName(action.kind);
  if (!said) {
    status_ = name + ": " + said.error().message;
    return;
  }
  status_ = *said;
  slices_changed_ = true;
  if (changesLabels(action.kind)) labels_changed_ = true;
  if (formats::isSaveAction(action.kind)) return;
  if (Status s = saveSession(); !s) status_ += "; the session could not be saved: " + s.error().message;
}

void StudioController::saveAll() {
  const StudioFiles& files = files_;
  formats::StudioAction labels = formats::makeAction(StudioActionKind::SaveLabels);
  labels.path = files.labels;
  formats::StudioAction seeds = formats::makeAction(StudioActionKind::SaveSeeds);
  seeds.path = files.seeds;
  std::string said;
  for (const formats::StudioAction& save : {labels, seeds}) {
    if (save.kind == StudioActionKind::SaveLabels && session_.labels().table.labels.empty()) continue;
    request(save);
    if (save.kind == StudioActionKind::SaveLabels && status_.rfind("saved ", 0) == 0)
      saved_labels_version_ = session_.labelsVersion();
    said += (said.empty() ? "" : "; ") + status_;
  }
  if (!files.session.empty()) {
    Status s = saveSession();
    said += "; " + (s ? "session saved to " + files.session.string() : s.error().message);
  }
  status_ = said;
}

void StudioController::saveAllIn(const std::filesystem::path& folder) {
  if (Status s = makeWritableFolder(folder); !s) {
    const std::string& why = s.error().message;
    status_ = "Save as: " + folder.string() + " cannot be written" +
              (why.rfind(kCannotBeMade, 0) == 0 ? ": " + why.substr(kCannotBeMade.size()) : std::string());
    return;
  }
  files_ = {folder / files_.labels.filename(), folder / files_.seeds.filename(),
            files_.session.empty() ? std::filesystem::path() : folder / files_.session.filename()};
  saveAll();
}

void StudioController::requestBuildModels() {
  if (busy()) {
    say("busy: building the models waits until the work under way is done");
  } else if (session_.labels().table.labels.empty()) {
    say("build models: no bones yet: segment first (G)");
  } else {
    build_models_ = true;
  }
}

Status StudioController::saveSession() const {
  if (files_.session.empty()) return {};
  return session_.saveSession(files_.session, view_.state());
}

}  // namespace osteon::studio_app
