// osteon view: the bones in 3D, to pick, move and check against each other.

#include "Command.h"
#include "common/AtomicFile.h"
#include "common/Text.h"
#include "viewer/ViewerInput.h"
#include "viewer/ViewerRun.h"

namespace osteon::app {
namespace {

struct ViewCliOptions {
  std::string input;
  std::string scene;
  std::string screenshot;
  std::string size = "1280x800";
  std::string select;
  std::string view = "anterior";
  bool no_help = false;
};

// Where Ctrl+S saves when no --scene is given: beside the input.
std::filesystem::path defaultSceneFile(const std::filesystem::path& input) {
  std::error_code ec;
  if (std::filesystem::is_directory(input, ec)) return input / "scene.json";
  const std::string name = input.filename().string();
  return input.parent_path() / (name.substr(0, name.find('.')) + ".scene.json");
}

Expected<std::pair<int, int>> parseSize(const std::string& text) {
  const auto parts = split(toLower(text), 'x');
  const auto w = parts.size() == 2 ? parseNumbers(parts[0], ',') : std::nullopt;
  const auto h = parts.size() == 2 ? parseNumbers(parts[1], ',') : std::nullopt;
  if (!w || !h || w->size() != 1 || h->size() != 1 || w->front() < 64 || h->front() < 64 || w->front() > 8192 ||
      h->front() > 8192)
    return badInput("--size: '" + text + "' is not WIDTHxHEIGHT in pixels (64 to 8192 each)");
  return std::pair<int, int>(static_cast<int>(w->front()), static_cast<int>(h->front()));
}

Status runView(RunContext& context, const ViewCliOptions& cli) {
  viewer::ViewerOptions options;
  auto size = parseSize(cli.size);
  if (!size) return size.error();
  std::tie(options.width, options.height) = *size;
  auto view = viewer::parseViewDirection(cli.view);
  if (!view) return view.error();
  options.view = *view;
  if (!cli.select.empty()) options.select = cli.select;
  options.show_help = !cli.no_help;
  options.screenshot = cli.screenshot;
  options.load_scene = !cli.scene.empty();
  options.scene_file = cli.scene.empty() ? defaultSceneFile(cli.input) : std::filesystem::path(cli.scene);
  if (!options.screenshot.empty())
    if (Status s = prepareOutputFolder(options.screenshot); !s) return s;  // before the long work

  auto params = meshParams(context.params);
  if (!params) return params.error();
  Stopwatch clock;
  context.console.info("loading bones from " + cli.input + " …");
  auto bones = viewer::loadViewerBones(cli.input, *params);
  if (!bones) return bones.error();
  context.console.info(std::to_string(bones->size()) + " bones in " + formatSeconds(clock.seconds()));
  return viewer::runViewer(*bones, options, [&](const std::string& line) { context.console.info(line); });
}

}  // namespace

void addViewCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<ViewCliOptions>();
  CLI::App* command = cli.add_subcommand(
      "view", "Show the bones in 3D: pick, move and rotate them; see overlaps and distances live");
  command->add_option("input", options->input, "label volume (.seg.nrrd, meshed by the osgdb_bones plugin) or a folder of meshes")
      ->required();
  command->add_option("--scene", options->scene,
                      "scene file of bone transforms: loaded at start, Ctrl+S saves to it (default: INPUT's name + .scene.json)");
  command->add_option("--screenshot", options->screenshot, "render once, write this PNG and exit (headless: use xvfb-run)");
  command->add_option("--size", options->size, "window size in pixels, WIDTHxHEIGHT")->capture_default_str();
  command->add_option("--select", options->select, "select this bone at start");
  command->add_option("--view", options->view, "camera from: anterior, posterior, left, right, superior, inferior")
      ->capture_default_str();
  command->add_flag("--no-help", options->no_help, "start with the help overlay hidden");
  addKeyOption(*command, context, "--smooth", "mesh.smoothing", "taubin, laplacian or none (label volumes)");
  addKeyOption(*command, context, "--simplify", "mesh.simplify_ratio", "keep this fraction of the triangles (label volumes)");
  command->callback([&body, options] { body = [options](RunContext& c) { return runView(c, *options); }; });
}

}  // namespace osteon::app
