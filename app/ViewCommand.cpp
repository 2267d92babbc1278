// osteon view: the bones in 3D, to pick, move and check against each other.

#include "Command.h"
#include "DisplayOptions.h"
#include "SceneBones.h"
#include "SceneWindow.h"
#include "common/AtomicFile.h"
#include "common/Text.h"
#include "common/WorkFolder.h"
#include "osgkit/Hud.h"
#include "viewer/BoneInteraction.h"
#include "viewer/ViewerInput.h"
#include "viewer/ViewerRun.h"

namespace osteon::app {
namespace {

struct ViewCliOptions {
  std::string input;
  std::string placements;
  std::string out;  // the folder Ctrl+S saves the placements in (default: beside INPUT)
  std::string screenshot;
  std::string select;
  std::string view = "anterior";
  bool no_help = false;
  std::optional<size_t> table_rows;
  DisplayCliOptions display;
  std::optional<double> at_s;
  std::optional<double> replay_s;
  std::string write_placements;
};

// A screenshot is a scene script's run, headless: the view, the selection, the
// tracker's replay, the screenshot, the placements saved.
formats::SceneScript screenshotScript(const ViewCliOptions& cli) {
  formats::SceneScript script;
  script.file = cli.input;
  script.bones = {formats::SceneBonesSource::Kind::Labels, cli.input};
  script.views["home"].from = toLower(cli.view);
  auto add = [&](formats::SceneStepKind kind) -> formats::SceneStep& {
    formats::SceneStep& step = script.steps.emplace_back();
    step.kind = kind;
    step.number = script.steps.size();
    return step;
  };
  add(formats::SceneStepKind::View).view = "home";
  if (!cli.select.empty()) add(formats::SceneStepKind::Select).bones = {cli.select};
  if (cli.replay_s) add(formats::SceneStepKind::Replay).seconds = *cli.replay_s;
  add(formats::SceneStepKind::Screenshot).file = std::filesystem::absolute(cli.screenshot);
  if (!cli.write_placements.empty())
    add(formats::SceneStepKind::SavePlacements).file = std::filesystem::absolute(cli.write_placements);
  return script;
}

Status runView(RunContext& context, const ViewCliOptions& cli) {
  viewer::ViewerOptions options;
  if (Status s = applyDisplayOptions(cli.display, options); !s) return s;
  options.tracker_time_s = cli.at_s;
  if ((cli.replay_s || !cli.write_placements.empty()) && cli.screenshot.empty())
    return badInput("--replay and --write-scene go with --screenshot");
  auto view = viewer::parseViewDirection(cli.view);
  if (!view) return view.error();
  options.view = *view;
  if (!cli.select.empty()) options.select = cli.select;
  options.show_help = !cli.no_help;
  options.table_rows = cli.table_rows;
  options.load_placements = !cli.placements.empty();
  options.placements_file =
      cli.placements.empty() ? viewer::defaultPlacementsFile(cli.input) : std::filesystem::path(cli.placements);
  if (cli.placements.empty() && cli.screenshot.empty()) {  // the window's Ctrl+S: --out, beside, or the data folder
    const std::filesystem::path file = options.placements_file;
    auto kept = chooseWorkFolder(file.parent_path(), file.stem().stem().string(), cli.out, "the placements are");
    if (!kept) return kept.error();
    options.placements_file = kept->folder / file.filename();
    if (!kept->notice.empty()) context.console.warning(kept->notice);
    options.notice = kept->notice;
  }
  if (!cli.screenshot.empty())
    if (Status s = prepareOutputFolder(cli.screenshot); !s) return s;  // before the long work

  auto params = meshParams(context.params);
  if (!params) return params.error();
  Stopwatch clock;
  context.console.info("loading bones from " + cli.input + " …");
  std::vector<std::string> warnings;
  auto bones = viewer::loadViewerBones(cli.input, *params, &warnings);
  if (!bones) return bones.error();
  for (const std::string& w : warnings) context.console.warning(w);
  context.console.info(std::to_string(bones->size()) + " bones in " + formatSeconds(clock.seconds()));
  auto info = [&](const std::string& line) { context.console.info(line); };
  if (cli.screenshot.empty()) return viewer::runViewer(*bones, options, info);

  if (options.select &&
      std::none_of(bones->begin(), bones->end(), [&](const TriangleMesh& b) { return b.name == *options.select; }))
    return badInput("--select: no bone named '" + *options.select + "' here");
  scene_app::SceneRunOptions run;
  run.display = options;
  run.headless = true;
  run.help_text = viewer::viewerHelpText();
  run.show_help = options.show_help;
  run.show_table = true;
  run.print_distances = true;
  if (options.load_placements) run.placements = options.placements_file;
  scene_app::SceneBones scene{std::move(*bones), {{scene_app::kSegmentedPlacement, {}}}};
  auto ran = scene_app::runScene(std::move(scene), screenshotScript(cli), run, info);
  return ran ? Status() : Status(ran.error());
}

}  // namespace

void addViewCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<ViewCliOptions>();
  CLI::App* command =
      cli.add_subcommand("view", "Show the bones in 3D: pick, move and rotate them; see overlaps and distances live");
  command
      ->add_option("input", options->input,
                   "label volume (.seg.nrrd or .nii.gz, meshed as osteon mesh does) or a folder of meshes")
      ->required();
  command->add_option(
      "--scene", options->placements,
      "scene file of bone transforms: loaded at start, Ctrl+S saves to it (default: INPUT's name + .scene.json)");
  command->add_option("--out", options->out,
                      "folder Ctrl+S saves the placements in, without --scene (default: beside INPUT, or the user's "
                      "data folder when that is read-only)");
  command->add_option("--screenshot", options->screenshot,
                      "render once, write this PNG and exit (headless: use xvfb-run)");
  command->add_option("--select", options->select, "select this bone at start");
  command->add_option("--view", options->view, "camera from: anterior, posterior, left, right, superior, inferior")
      ->capture_default_str();
  command->add_flag("--no-help", options->no_help, "start with the help overlay hidden");
  command->add_option("--table-rows", options->table_rows,
                      "most bone pairs in the distance table: overlapping, then nearest first (0: all; default " +
                          std::to_string(osgkit::Hud::kDefaultTableRows) + ")");
  addDisplayOptions(*command, options->display);
  command->add_option("--at", options->at_s, "poll the tracker at this time in seconds (screenshots of a timeline)");
  command->add_option("--replay", options->replay_s,
                      "with --screenshot: play the tracker from 0 to this time first (60 Hz)");
  command->add_option("--write-scene", options->write_placements,
                      "with --screenshot: save the bones' poses here afterwards");
  addKeyOption(*command, context, "--smooth", "mesh.smoothing", "taubin, laplacian or none (label volumes)");
  addKeyOption(*command, context, "--simplify", "mesh.simplify_ratio",
               "keep this fraction of the triangles (label volumes)");
  command->callback([&body, options] { body = [options](RunContext& c) { return runView(c, *options); }; });
}

}  // namespace osteon::app
