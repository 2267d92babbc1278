// osteon view: the bones in 3D, to pick, move and check against each other.

#include "Command.h"
#include "common/AtomicFile.h"
#include "common/Text.h"
#include "device/TrackerFactory.h"
#include "formats/DisplayConfigFile.h"
#include "viewer/ViewerInput.h"
#include "viewer/ViewerRun.h"

namespace osteon::app {
namespace {

struct ViewCliOptions {
  std::string input;
  std::string placements;
  std::string screenshot;
  std::optional<std::string> size;  // default 1280x800
  std::string select;
  std::string view = "anterior";
  bool no_help = false;
  std::string display;  // a display config file
  std::optional<std::string> stereo, screen_mm, tracker;
  std::optional<double> distance_mm, ipd_mm;
  std::optional<double> at_s;
  std::optional<double> replay_s;
  std::string write_placements;
};

// Where Ctrl+S saves when no --scene is given: beside the input.
// "WIDTHxHEIGHT" with both within [low, high]; errors name the option.
Expected<std::pair<double, double>> parseExtent(const std::string& text, const std::string& option, double low,
                                               double high, const std::string& unit) {
  const auto parts = split(toLower(text), 'x');
  const auto w = parts.size() == 2 ? parseNumbers(parts[0], ',') : std::nullopt;
  const auto h = parts.size() == 2 ? parseNumbers(parts[1], ',') : std::nullopt;
  if (!w || !h || w->size() != 1 || h->size() != 1 || w->front() < low || h->front() < low || w->front() > high ||
      h->front() > high)
    return badInput(option + ": '" + text + "' is not WIDTHxHEIGHT in " + unit + " (" + formatNumber(low) + " to " +
                    formatNumber(high) + " each)");
  return std::pair<double, double>(w->front(), h->front());
}

// The display: a config file, or one monitor from --screen and --distance; then
// --stereo, --ipd and --tracker override what the file says.
Status applyDisplayOptions(const ViewCliOptions& cli, viewer::ViewerOptions& options) {
  auto size = parseExtent(cli.size.value_or("1280x800"), "--size", 64, 8192, "pixels");
  if (!size) return size.error();
  const int width = static_cast<int>(size->first), height = static_cast<int>(size->second);
  if (!cli.display.empty()) {
    if (cli.screen_mm || cli.distance_mm)
      return badInput("--screen and --distance describe one monitor; " + cli.display + " already gives the screens");
    auto config = formats::readDisplayConfig(cli.display);
    if (!config) return config.error();
    options.display = std::move(*config);
    options.life_size = true;
    if (cli.size)  // every window this size, not fullscreen: a CAVE's config tried on a desktop
      for (device::WindowConfig& w : options.display.windows) {
        w.width = width;
        w.height = height;
        w.fullscreen = false;
      }
  } else {
    auto screen = parseExtent(cli.screen_mm.value_or("520x325"), "--screen", 50, 20000, "mm");
    if (!screen) return screen.error();
    const double distance = cli.distance_mm.value_or(600);
    if (distance < 100 || distance > 20000) return badInput("--distance: must be within 100 … 20000 mm");
    options.display = device::singleScreenDisplay(screen->first, screen->second, distance, 64, width, height);
  }
  if (cli.ipd_mm) {
    if (*cli.ipd_mm < 40 || *cli.ipd_mm > 90) return badInput("--ipd: must be within 40 … 90 mm");
    options.display.interpupillary_mm = *cli.ipd_mm;
  }
  if (cli.stereo) {
    auto stereo = device::parseStereoMode(*cli.stereo);
    if (!stereo) return badInput("--stereo: unknown mode '" + *cli.stereo + "' (" + device::stereoModeNames() + ")");
    options.display.stereo = *stereo;
  }
  if (cli.tracker) {
    auto tracker = device::parseTrackerSpec(*cli.tracker, options.display.tracker);
    if (!tracker) return tracker.error();
    options.display.tracker = *tracker;
  }
  return {};
}

Status runView(RunContext& context, const ViewCliOptions& cli) {
  viewer::ViewerOptions options;
  if (Status s = applyDisplayOptions(cli, options); !s) return s;
  options.tracker_time_s = cli.at_s;
  options.replay_s = cli.replay_s;
  options.write_placements = cli.write_placements;
  if ((cli.replay_s || !cli.write_placements.empty()) && cli.screenshot.empty())
    return badInput("--replay and --write-scene go with --screenshot");
  auto view = viewer::parseViewDirection(cli.view);
  if (!view) return view.error();
  options.view = *view;
  if (!cli.select.empty()) options.select = cli.select;
  options.show_help = !cli.no_help;
  options.screenshot = cli.screenshot;
  options.load_placements = !cli.placements.empty();
  options.placements_file =
      cli.placements.empty() ? viewer::defaultPlacementsFile(cli.input) : std::filesystem::path(cli.placements);
  if (!options.screenshot.empty())
    if (Status s = prepareOutputFolder(options.screenshot); !s) return s;  // before the long work

  auto params = meshParams(context.params);
  if (!params) return params.error();
  Stopwatch clock;
  context.console.info("loading bones from " + cli.input + " …");
  std::vector<std::string> warnings;
  auto bones = viewer::loadViewerBones(cli.input, *params, &warnings);
  if (!bones) return bones.error();
  for (const std::string& w : warnings) context.console.warning(w);
  context.console.info(std::to_string(bones->size()) + " bones in " + formatSeconds(clock.seconds()));
  return viewer::runViewer(*bones, options, [&](const std::string& line) { context.console.info(line); });
}

}  // namespace

void addViewCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<ViewCliOptions>();
  CLI::App* command = cli.add_subcommand(
      "view", "Show the bones in 3D: pick, move and rotate them; see overlaps and distances live");
  command->add_option("input", options->input, "label volume (.seg.nrrd or .nii.gz, meshed as osteon mesh does) or a folder of meshes")
      ->required();
  command->add_option(
      "--scene", options->placements,
      "scene file of bone transforms: loaded at start, Ctrl+S saves to it (default: INPUT's name + .scene.json)");
  command->add_option("--screenshot", options->screenshot, "render once, write this PNG and exit (headless: use xvfb-run)");
  command->add_option("--size", options->size, "window size in pixels, WIDTHxHEIGHT (default 1280x800; with --display: every window, not fullscreen)");
  command->add_option("--display", options->display, "display config (YAML): screens, windows, stereo, eyes, tracker; see config/displays/");
  command->add_option("--select", options->select, "select this bone at start");
  command->add_option("--view", options->view, "camera from: anterior, posterior, left, right, superior, inferior")
      ->capture_default_str();
  command->add_flag("--no-help", options->no_help, "start with the help overlay hidden");
  command->add_option("--stereo", options->stereo, std::string("stereo mode (default mono): ") + device::stereoModeNames());
  command->add_option("--screen", options->screen_mm, "one monitor: the image's size on the screen, WIDTHxHEIGHT mm (default 520x325)");
  command->add_option("--distance", options->distance_mm, "one monitor: the untracked head's distance from the screen, mm (default 600)");
  command->add_option("--ipd", options->ipd_mm, "interpupillary distance, mm (default 64)");
  command->add_option("--tracker", options->tracker, "tracker (default none): none, desktop (the mouse is the stylus), simulated:TIMELINE.json, dtrack:PORT, opentrack:PORT");
  command->add_option("--at", options->at_s, "poll the tracker at this time in seconds (screenshots of a timeline)");
  command->add_option("--replay", options->replay_s, "with --screenshot: play the tracker from 0 to this time first (60 Hz)");
  command->add_option("--write-scene", options->write_placements,
                      "with --screenshot: save the bones' poses here afterwards");
  addKeyOption(*command, context, "--smooth", "mesh.smoothing", "taubin, laplacian or none (label volumes)");
  addKeyOption(*command, context, "--simplify", "mesh.simplify_ratio", "keep this fraction of the triangles (label volumes)");
  command->callback([&body, options] { body = [options](RunContext& c) { return runView(c, *options); }; });
}

}  // namespace osteon::app
