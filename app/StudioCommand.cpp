// osteon studio: the interactive segmentation's session, from CT to validated
// labels. In its window (app/studio/StudioWindow.h) by default; with --script
// it runs a studio script without one: find seeds, accept them into bones,
// segment, correct, save; --screenshot then draws the window once into a PNG.

#include <cstdio>
#include <filesystem>
#include <optional>

#include "Command.h"
#include "DisplayOptions.h"
#include "Parameters.h"
#include "StereoSeedWindow.h"
#include "StudioView.h"
#include "StudioWindow.h"
#include "VolumeLoading.h"
#include "formats/StudioScript.h"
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

// Build models: every bone meshed as osteon mesh makes it, then the handling view
// (osteon view's: pick, move, undo, distances, overlaps) until its Esc.
Status buildAndHandle(RunContext& context, const studio::StudioSession& session, const mesh::BoneMeshParams& params,
                      const viewer::ViewerOptions& handling) {
  Console& c = context.console;
  Stopwatch clock;
  c.info("build models: meshing " + std::to_string(session.labels().table.labels.size()) + " bones …");
  auto meshes = mesh::meshBones(session.labels(), params);
  if (!meshes) return meshes.error();
  std::vector<TriangleMesh> bones;  // a bone whose voxels were all erased has no surface
  size_t triangles = 0;
  for (TriangleMesh& m : meshes->meshes)
    if (m.triangleCount() > 0) triangles += m.triangleCount(), bones.push_back(std::move(m));
  if (bones.empty()) return badInput("build models: no bone has any voxels");
  c.info("build models: " + std::to_string(bones.size()) + " bones, " + withThousands(triangles) + " triangles in " +
         formatSeconds(clock.seconds()) + "; Esc in the handling view comes back");
  return viewer::runViewer(bones, handling, [&](const std::string& line) { c.info(line); });
}

Status runStudio(RunContext& context, const StudioOptions& options) {
  Console& c = context.console;
  std::vector<formats::StudioAction> script;
  if (!options.script.empty()) {  // a bad script is refused before any long work
    auto read = formats::readStudioScript(options.script);
    if (!read) return read.error();
    script = std::move(*read);
  }
  if (options.replay_s && options.screenshot.empty()) return badInput("--replay goes with --screenshot");
  if (!options.screenshot.empty()) {  // refused before any long work, as a bad script is
    const std::filesystem::path folder = std::filesystem::path(options.screenshot).parent_path();
    std::error_code ec;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
      return badInput("--screenshot " + options.screenshot + ": the folder " + folder.string() + " does not exist");
  }
  const bool windowed = options.script.empty() && options.screenshot.empty();
  std::string input = options.input;
  std::string session_file = options.session;
  if (windowed && session_file.empty() && !input.empty())  // the window always keeps its work
    session_file = studio_app::studioFilesBeside(input).session.string();
  auto saved = readSessionIfAny(session_file);
  if (!saved) return saved.error();
  if (input.empty() && *saved) input = (*saved)->ct.path.string();
  if (input.empty()) return badInput("studio: give the CT (INPUT), or a --session file that names it");
  auto params = segmentationParams(context.params);
  if (!params) return params.error();
  auto mesh_params = meshParams(context.params);  // Build models: as osteon mesh makes them
  if (!mesh_params) return mesh_params.error();
  viewer::ViewerOptions handling;
  if (Status s = applyDisplayOptions(options.display, handling); !s) return s;
  studio_app::StudioWindowOptions window;
  if (options.display.size && options.display.display.empty()) {  // --size: the studio's window too
    window.width = handling.display.windows.front().width;
    window.height = handling.display.windows.front().height;
  }

  Stopwatch total;
  auto loaded = loadCt(context, input);
  if (!loaded) {
    if (*saved) return badInput(session_file + ": its CT cannot be read: " + loaded.error().message);
    return loaded.error();
  }
  c.info(input + ": " + describeGeometry(loaded->volume.geometry));
  const formats::CtFingerprint fingerprint = studio::fingerprintOf(loaded->volume, std::filesystem::absolute(input));
  if (*saved)
    if (Status s = studio::checkSameCt((*saved)->ct, fingerprint, session_file); !s) return s;
  auto opened = studio::StudioSession::open(loaded->volume, *params, fingerprint, c.progressBar());
  c.endProgress();
  if (!opened) return opened.error();
  studio::StudioSession& session = **opened;
  loaded->volume = CtVolume();
  studio_app::StudioView view(session.ct().smoothed.geometry);
  const auto info = [&c](const std::string& line) { c.info(line); };
  const auto autosave = [&]() -> Status {
    return session_file.empty() ? Status{} : session.saveSession(session_file, view.state());
  };
  if (*saved) {
    if (Status s = studio::runStudioScript(session, (*saved)->log, session_file, {}, c.progressBar()); !s) return s;
    c.endProgress();
    std::string where;
    if ((*saved)->view) {
      view.restore(*(*saved)->view, session.ct().smoothed.geometry);
      const Vec3& p = view.crosshair();
      char text[160];
      std::snprintf(text, sizeof text, "; the view at LPS (%.1f, %.1f, %.1f) mm, window %.0f, level %.0f HU", p[0],
                    p[1], p[2], view.window().window, view.window().level);
      where = text;
    }
    c.info(session_file + ": reopened after " + std::to_string((*saved)->log.size()) + " actions" + where);
  }
  if (!options.seeds.empty()) {
    formats::StudioAction open = formats::makeAction(formats::StudioActionKind::OpenSeeds);
    open.path = options.seeds;
    auto said = session.perform(open);
    if (!said) return said.error();
    c.info(*said);
    if (Status s = autosave(); !s) return s;
  }
  studio_app::StudioFiles files = studio_app::studioFilesBeside(input);
  files.session = session_file;
  studio_app::StudioController controller(session, view, files);
  if (windowed) {
    c.info("studio: the session is saved to " + session_file + " after every action; H shows the keys");
    handling.placements_file = viewer::defaultPlacementsFile(input);
    while (true) {
      auto ended = studio_app::runStudioWindow(controller, window);
      if (!ended) return ended.error();
      if (*ended == studio_app::StudioWindowEnd::Closed) return {};
      // The studio comes back whatever happened there: nothing of the session is lost.
      const bool stereo = *ended == studio_app::StudioWindowEnd::StereoSeeds;
      const Status done = stereo ? studio_app::runStereoSeedView(controller, {handling.display, {}, 0}, info)
                                 : buildAndHandle(context, session, *mesh_params, handling);
      controller.say(done ? (stereo ? "back from the stereo seed view" : "back from the handling view")
                          : done.error().message);
      c.info("studio: " + controller.status());
    }
  }
  for (size_t n = 0; n < script.size(); ++n) {
    const std::string step = studio::stepName(n, script[n]);
    auto said = formats::isViewAction(script[n].kind) ? view.perform(script[n], session)
                                                      : session.perform(script[n], c.progressBar());
    c.endProgress();
    if (!said) return Error{said.error().kind, options.script + ": " + step + ": " + said.error().message};
    c.info(step + ": " + *said);
    if (Status s = autosave(); !s) return s;  // after every action: a killed run loses at most one
  }
  if (options.replay_s) {
    if (Status s =
            studio_app::runStereoSeedView(controller, {handling.display, options.screenshot, *options.replay_s}, info);
        !s)
      return s;
    c.info("stereo seed view: " + controller.status());
  } else if (!options.screenshot.empty()) {
    formats::StudioAction shot = formats::makeAction(formats::StudioActionKind::Screenshot);
    shot.path = options.screenshot;
    auto said = view.perform(shot, session);
    if (!said) return Error{said.error().kind, "--screenshot " + options.screenshot + ": " + said.error().message};
    c.info(*said);
  }
  for (const std::string& name : session.historyNames()) c.detail("  history: " + name);
  const bool saved_now = !options.session.empty() && (!script.empty() || !options.seeds.empty());
  c.info(std::to_string(script.size()) + " steps in " + formatSeconds(total.seconds()) +
         (saved_now ? "; session saved to " + options.session : "") + "; " +
         std::to_string(session.historyNames().size()) + " steps to undo");
  return {};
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
