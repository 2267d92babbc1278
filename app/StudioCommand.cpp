// osteon studio: the interactive segmentation's session, from CT to validated
// labels. In its window (app/studio/StudioWindow.h) by default; with --script
// it runs a studio script without one: find seeds, accept them into bones,
// segment, correct, save; --screenshot then draws the window once into a PNG.

#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <optional>

#include "Command.h"
#include "DisplayOptions.h"
#include "Parameters.h"
#include "StereoSeedWindow.h"
#include "StudioView.h"
#include "StudioWindow.h"
#include "VolumeLoading.h"
#include "WorkPlace.h"
#include "common/Text.h"
#include "formats/StudioScript.h"
#include "io/LabelVolumeIO.h"
#include "mesh/BoneMeshing.h"
#include "segmentation/Segmenter.h"
#include "studio/StudioSession.h"

namespace osteon::app {
namespace {

struct StudioOptions {
  std::string input;
  std::string script;
  std::string seeds;
  std::string session;
  std::string series;  // a DICOM folder's series, as the other commands take it
  std::string out;     // where the window keeps its work instead of beside the CT
  std::string screenshot;
  std::optional<double> replay_s;  // with --screenshot: the stereo seed view's, after the tracker's replay
  DisplayCliOptions display;       // the handling and stereo seed views', as osteon view takes them
};

// The session file's saved state, when the file exists; nothing for a new one.
Expected<std::optional<formats::StudioSessionFile>> readSessionIfAny(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec)) return std::optional<formats::StudioSessionFile>();
  auto saved = formats::readStudioSession(path);
  if (!saved) return saved.error();
  return std::optional<formats::StudioSessionFile>(std::move(*saved));
}

// `path` renamed to PATH.corrupt-YYYYMMDD-HHMMSS (UTC); the new name.
Expected<std::string> moveAside(const std::string& path) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&now));
  const std::string aside = path + ".corrupt-" + stamp;
  std::error_code ec;
  std::filesystem::rename(path, aside, ec);
  if (ec) return badInput(aside + ": " + ec.message());
  return aside;
}

// Build models: every bone meshed as osteon mesh makes it, then the handling view
// (osteon view's: pick, move, undo, distances, overlaps) until its Esc.
// Build models' handling view, on the meshes the studio's window made while it drew.
Status handleModels(RunContext& context, std::vector<TriangleMesh> meshes, const viewer::ViewerOptions& handling) {
  Console& c = context.console;
  std::vector<TriangleMesh> bones;  // a bone whose voxels were all erased has no surface
  size_t triangles = 0;
  for (TriangleMesh& m : meshes)
    if (m.triangleCount() > 0) triangles += m.triangleCount(), bones.push_back(std::move(m));
  if (bones.empty()) return badInput("build models: no bone has any voxels");
  c.info("build models: " + std::to_string(bones.size()) + " bones, " + withThousands(triangles) +
         " triangles; Esc in the handling view comes back");
  return viewer::runViewer(bones, handling, [&](const std::string& line) { c.info(line); });
}

// The checks made before any long work: the script read (a bad one refused),
// --replay only with --screenshot, a screenshot's folder there.
Expected<std::vector<formats::StudioAction>> checkedScript(const StudioOptions& options) {
  std::vector<formats::StudioAction> script;
  if (!options.script.empty()) {
    auto read = formats::readStudioScript(options.script);
    if (!read) return read.error();
    script = std::move(*read);
  }
  if (options.replay_s && options.screenshot.empty()) return badInput("--replay goes with --screenshot");
  if (!options.screenshot.empty()) {
    const std::filesystem::path folder = std::filesystem::path(options.screenshot).parent_path();
    std::error_code ec;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
      return badInput("--screenshot " + options.screenshot + ": the folder " + folder.string() + " does not exist");
  }
  return script;
}

// How the studio's other views show: Build models' meshes, the handling and
// stereo seed views (osteon view's display options), the studio's window size.
struct StudioDisplays {
  mesh::BoneMeshParams mesh;
  viewer::ViewerOptions handling;
  studio_app::StudioWindowOptions window;
};

Expected<StudioDisplays> displaysOf(RunContext& context, const StudioOptions& options) {
  StudioDisplays d;
  auto mesh_params = meshParams(context.params);  // Build models: as osteon mesh makes them
  if (!mesh_params) return mesh_params.error();
  d.mesh = *mesh_params;
  if (Status s = applyDisplayOptions(options.display, d.handling); !s) return s.error();
  if (options.display.size && options.display.display.empty()) {  // --size: the studio's window too
    d.window.width = d.handling.display.windows.front().width;
    d.window.height = d.handling.display.windows.front().height;
  }
  return d;
}

// A studio run's session: its CT open, its saved session (if any) replayed and
// its view restored, the --seeds file opened.
struct OpenStudio {
  std::string input, session_file;
  std::unique_ptr<studio::StudioSession> session;
  std::unique_ptr<studio_app::StudioView> view;
  std::vector<std::string> notices;  // what the window's status line says first (the terminal has them too)
  studio_app::StudioFiles files;     // where the work is kept (WorkPlace.h); the session, session_file
  Status autosave() const {
    return session_file.empty() ? Status{} : session->saveSession(session_file, view->state());
  }
};

// Replays the saved session's log and restores its view; says where it left off.
Status reopen(Console& c, OpenStudio& open, const formats::StudioSessionFile& saved) {
  if (Status s = studio::runStudioScript(*open.session, saved.log, open.session_file, {}, c.progressBar()); !s)
    return s;
  c.endProgress();
  std::string where;
  if (saved.view) {
    open.view->restore(*saved.view, open.session->ct().smoothed.geometry);
    const Vec3& p = open.view->crosshair();
    char text[160];
    std::snprintf(text, sizeof text, "; the view at LPS (%.1f, %.1f, %.1f) mm, window %.0f, level %.0f HU", p[0], p[1],
                  p[2], open.view->window().window, open.view->window().level);
    where = text;
  }
  const std::string reopened = "reopened after " + std::to_string(saved.log.size()) + " actions" + where;
  c.info(open.session_file + ": " + reopened);
  open.notices.push_back("session " + reopened);
  return {};
}

// Files a save left half-written when its process was killed (AtomicFile's
// ".NAME.partial-PID-N.EXT" beside the target), for the studio's files beside the
// CT and the session; only those whose process is gone. Says which it removed.
std::vector<std::string> removeLeftPartials(const std::vector<std::filesystem::path>& targets) {
  std::vector<std::string> removed;
  for (const std::filesystem::path& target : targets) {
    const std::string ext = compoundExtension(target), name = target.filename().string();
    const std::string prefix = "." + name.substr(0, name.size() - ext.size()) + ".partial-";
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(
             target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path(), ec)) {
      const std::string file = entry.path().filename().string();
      if (file.rfind(prefix, 0) != 0 || file.size() < prefix.size() + ext.size() ||
          file.compare(file.size() - ext.size(), ext.size(), ext) != 0)
        continue;
      const long pid = std::strtol(file.c_str() + prefix.size(), nullptr, 10);
      if (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)) continue;  // still writing
      if (std::filesystem::remove(entry.path(), ec)) removed.push_back(entry.path().string());
    }
  }
  return removed;
}

Expected<OpenStudio> openStudio(RunContext& context, const StudioOptions& options, bool windowed) {
  Console& c = context.console;
  OpenStudio open{options.input, options.session, nullptr, nullptr, {}, {}};
  bool placed = false;
  auto place = [&]() -> Status {  // where the work is kept, once the CT is known
    if (placed || open.input.empty()) return {};
    if (!windowed && options.out.empty()) {  // a script saves where its steps say: nothing to choose
      open.files = studio_app::studioFilesBeside(open.input);
      return placed = true, Status{};
    }
    auto chosen = studio_app::chooseWorkPlace(open.input, options.out);
    if (!chosen) return chosen.error();
    open.files = chosen->files;
    if (!chosen->notice.empty()) c.warning(chosen->notice), open.notices.push_back(chosen->notice);
    placed = true;
    return {};
  };
  if (Status s = place(); !s) return s.error();
  if (windowed && open.session_file.empty() && !open.input.empty())  // the window always keeps its work
    open.session_file = open.files.session.string();
  auto saved = readSessionIfAny(open.session_file);
  if (!saved && open.input.empty())
    return badInput(saved.error().message + " (give the CT as INPUT to start a new session instead)");
  if (!saved) {  // the CT still opens: the unreadable session is kept aside, not lost
    auto aside = moveAside(open.session_file);
    if (!aside) return badInput(saved.error().message + "; and it cannot be moved aside: " + aside.error().message);
    c.warning(saved.error().message + ": moved aside to " + *aside + "; the CT opens with a new session");
    open.notices.push_back("the session file could not be read: moved aside to " + *aside + "; a new session");
    saved = std::optional<formats::StudioSessionFile>();
  }
  if (open.input.empty() && *saved) open.input = (*saved)->ct.path.string();
  if (open.input.empty()) return badInput("studio: give the CT (INPUT), or a --session file that names it");
  if (Status s = place(); !s) return s.error();
  std::vector<std::filesystem::path> ours = {open.files.labels, open.files.seeds, open.files.session};
  if (!open.session_file.empty()) ours.push_back(open.session_file);
  for (const std::string& left : removeLeftPartials(ours)) {
    c.warning(left + ": half written when its save was cut off; removed");
    open.notices.push_back("removed " + left + ", half written when its save was cut off");
  }
  auto params = segmentationParams(context.params);
  if (!params) return params.error();
  context.params.read.series_uid = options.series;
  auto loaded = loadCt(context, open.input);
  if (!loaded) {
    if (*saved) return badInput(open.session_file + ": its CT cannot be read: " + loaded.error().message);
    return loaded.error();
  }
  c.info(open.input + ": " + describeGeometry(loaded->volume.geometry));
  const formats::CtFingerprint fingerprint =
      studio::fingerprintOf(loaded->volume, std::filesystem::absolute(open.input));
  if (*saved)
    if (Status s = studio::checkSameCt((*saved)->ct, fingerprint, open.session_file); !s) return s.error();
  auto session = studio::StudioSession::open(loaded->volume, *params, fingerprint, c.progressBar());
  c.endProgress();
  if (!session) return session.error();
  open.session = std::move(*session);
  loaded->volume = CtVolume();
  open.view = std::make_unique<studio_app::StudioView>(open.session->ct().smoothed.geometry);
  if (*saved)
    if (Status s = reopen(c, open, **saved); !s) return s.error();
  if (!options.seeds.empty()) {
    formats::StudioAction seeds = formats::makeAction(formats::StudioActionKind::OpenSeeds);
    seeds.path = options.seeds;
    auto said = open.session->perform(seeds);
    if (!said) return said.error();
    c.info(*said);
    if (Status s = open.autosave(); !s) return s.error();
  }
  return open;
}

// The window, and the views it opens (Build models' handling view, the stereo
// seed view), until the user closes it; the studio comes back whatever happened
// in them: nothing of the session is lost.
Status runWindowed(RunContext& context, studio_app::StudioController& controller, const OpenStudio& open,
                   StudioDisplays& displays) {
  Console& c = context.console;
  c.info("studio: the session is saved to " + open.session_file + " after every action; H shows the keys");
  displays.handling.placements_file = viewer::defaultPlacementsFile(open.input);
  displays.handling.esc_does = "back to the studio";
  const auto info = [&c](const std::string& line) { c.info(line); };
  std::vector<TriangleMesh> built;
  displays.window.built_models = &built;
  displays.window.mesh = displays.mesh;
  while (true) {
    auto ended = studio_app::runStudioWindow(controller, displays.window);
    if (!ended) return ended.error();
    if (*ended == studio_app::StudioWindowEnd::Closed) return {};
    const bool stereo = *ended == studio_app::StudioWindowEnd::StereoSeeds;
    const Status done = stereo ? studio_app::runStereoSeedView(controller, {displays.handling.display, {}, 0}, info)
                               : handleModels(context, std::move(built), displays.handling);
    controller.say(done ? (stereo ? "back from the stereo seed view" : "back from the handling view")
                        : done.error().message);
    c.info("studio: " + controller.status());
  }
}

// The script's steps (the view's to the view, the session saved after each), then
// the stereo seed view's replay or the screenshot, then what was done.
Status runScripted(RunContext& context, studio_app::StudioController& controller, const OpenStudio& open,
                   const StudioOptions& options, const std::vector<formats::StudioAction>& script,
                   const StudioDisplays& displays, const Stopwatch& total) {
  Console& c = context.console;
  studio::StudioScriptHooks hooks;
  hooks.perform = [&](const formats::StudioAction& action) {
    auto said = formats::isViewAction(action.kind) ? open.view->perform(action, *open.session)
                                                   : open.session->perform(action, c.progressBar());
    c.endProgress();
    return said;
  };
  hooks.after_step = [&] { return open.autosave(); };  // a killed run loses at most one action
  if (Status s = studio::runStudioScript(
          *open.session, script, options.script, [&c](const std::string& line) { c.info(line); }, {}, hooks);
      !s)
    return s;
  if (options.replay_s) {
    const auto info = [&c](const std::string& line) { c.info(line); };
    if (Status s = studio_app::runStereoSeedView(
            controller, {displays.handling.display, options.screenshot, *options.replay_s}, info);
        !s)
      return s;
    c.info("stereo seed view: " + controller.status());
  } else if (!options.screenshot.empty()) {
    formats::StudioAction shot = formats::makeAction(formats::StudioActionKind::Screenshot);
    shot.path = options.screenshot;
    auto said = open.view->perform(shot, *open.session);
    if (!said) return Error{said.error().kind, "--screenshot " + options.screenshot + ": " + said.error().message};
    c.info(*said);
  }
  for (const std::string& name : open.session->historyNames()) c.detail("  history: " + name);
  const bool saved_now = !options.session.empty() && (!script.empty() || !options.seeds.empty());
  c.info(std::to_string(script.size()) + " steps in " + formatSeconds(total.seconds()) +
         (saved_now ? "; session saved to " + options.session : "") + "; " +
         std::to_string(open.session->historyNames().size()) + " steps to undo");
  return {};
}

// Whether the labels file beside the CT holds these labels (a reopened session's Esc
// then quits at once: nothing would be lost).
bool labelsOnDiskAre(const std::filesystem::path& file, const LabelledVolume& labels) {
  if (labels.table.labels.empty()) return true;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return false;
  auto disk = io::readLabelVolume(file);
  if (!disk || disk->image.voxels != labels.image.voxels || disk->table.labels.size() != labels.table.labels.size())
    return false;
  for (size_t l = 0; l < labels.table.labels.size(); ++l)
    if (disk->table.labels[l].name != labels.table.labels[l].name) return false;
  return true;
}

Status runStudio(RunContext& context, const StudioOptions& options) {
  auto script = checkedScript(options);
  if (!script) return script.error();
  auto displays = displaysOf(context, options);
  if (!displays) return displays.error();
  Stopwatch total;
  const bool windowed = options.script.empty() && options.screenshot.empty();
  auto open = openStudio(context, options, windowed);
  if (!open) return open.error();
  studio_app::StudioFiles files = open->files;
  files.session = open->session_file;
  studio_app::StudioController controller(*open->session, *open->view, files);
  if (!open->notices.empty()) controller.say(join(open->notices, "; "));  // the window's status line says them first
  // Only the window asks before quitting; a script or a screenshot reads no labels file for it.
  if (windowed && labelsOnDiskAre(files.labels, open->session->labels())) controller.markLabelsSaved();
  if (windowed) return runWindowed(context, controller, *open, *displays);
  return runScripted(context, controller, *open, options, *script, *displays, total);
}

}  // namespace

void addStudioCommand(CLI::App& cli, RunContext& /*context*/, CommandBody& body) {
  auto options = std::make_shared<StudioOptions>();
  CLI::App* command = cli.add_subcommand(
      "studio", "Validate seeds, segment and correct labels: in a window, or a studio script without one");
  command->add_option(
      "input", options->input,
      "DICOM folder or .nrrd/.nii/.nii.gz/.mha CT volume (may be left out with a --session that names it)");
  command->add_option("--script", options->script,
                      "studio script (.studio.json) to run, step by step, without a window");
  command->add_option("--session", options->session,
                      "session file (.session.json): reopened when it exists (its CT must be unchanged), saved after "
                      "every action (the window's default: INPUT's name with .session.json, beside it)");
  command->add_option("--seeds", options->seeds, "seeds (.mrk.json, with their states) to start from");
  command->add_option("--series", options->series, "SeriesInstanceUID to read from a folder with several series");
  command->add_option("--out", options->out,
                      "folder for the window's work (labels, seeds, session; default: beside the CT, or the user's "
                      "data folder when the CT's folder is read-only)");
  addDisplayOptions(*command, options->display);  // for the handling view (M) and the stereo seed view (V)
  command->add_option("--screenshot", options->screenshot,
                      "write the window (four-up: slices and the 3D view) as a PNG after the script, or after "
                      "reopening, and exit: no interactive window (needs an X display)");
  command
      ->add_option("--replay", options->replay_s,
                   "with --screenshot: open the stereo seed view on the display (--stereo, --tracker, --display), "
                   "play the tracker from 0 to this time (60 Hz; its stylus places and validates seeds), then "
                   "write that view instead of the four-up")
      ->check(CLI::NonNegativeNumber);
  command->callback([&body, options] { body = [options](RunContext& c) { return runStudio(c, *options); }; });
}

}  // namespace osteon::app
