// osteon run: a scene script (a demo, a lesson, a scripted test) in a window, or
// headless: screenshots written, exit 0 when every check holds, 3 when one fails,
// 2 for a bad script.

#include "Command.h"
#include "DisplayOptions.h"
#include "SceneBones.h"
#include "SceneWindow.h"
#include "common/AtomicFile.h"
#include "formats/SceneScript.h"

namespace osteon::app {
namespace {

struct RunCliOptions {
  std::string script;
  std::string output;
  bool headless = false;
  DisplayCliOptions display;
};

// The script's display, then the command line's options over it.
DisplayCliOptions displayOf(const formats::SceneDisplay& scripted, const DisplayCliOptions& cli) {
  DisplayCliOptions d;
  if (scripted.config) d.display = scripted.config->string();
  d.size = scripted.size;
  d.stereo = scripted.stereo;
  d.tracker = scripted.tracker;
  d.screen_mm = scripted.screen_mm;
  d.distance_mm = scripted.distance_mm;
  if (!cli.display.empty()) {
    d.display = cli.display;
    d.screen_mm.reset();
    d.distance_mm.reset();
  }
  for (auto [target, given] : {std::pair{&d.size, &cli.size},
                               {&d.stereo, &cli.stereo},
                               {&d.tracker, &cli.tracker},
                               {&d.screen_mm, &cli.screen_mm}})
    if (*given) *target = *given;
  if (cli.distance_mm) d.distance_mm = cli.distance_mm;
  d.overlay_screen = cli.overlay_screen;
  if (cli.ipd_mm) d.ipd_mm = cli.ipd_mm;
  return d;
}

Status runRun(RunContext& context, const RunCliOptions& cli) {
  Console& c = context.console;
  auto script = formats::readSceneScript(cli.script);  // a bad script is refused before any long work
  if (!script) return script.error();
  scene_app::SceneRunOptions options;
  options.headless = cli.headless;
  const std::string stem = script->file.filename().string().substr(0, script->file.filename().string().find('.'));
  options.output = cli.output.empty() ? std::filesystem::path("osteon-out") / stem : std::filesystem::path(cli.output);
  if (Status s = applyDisplayOptions(displayOf(script->display, cli.display), options.display); !s)
    return badInput(cli.script + ": display: " + s.error().message);
  if (Status s = prepareOutputFolder(options.output / "x.png"); !s) return s;

  auto params = meshParams(context.params);
  if (!params) return params.error();
  Stopwatch clock;
  c.info("loading the bones of " + cli.script + " …");
  auto bones = scene_app::loadSceneBones(*script, *params, [&](const std::string& line) { c.info(line); });
  if (!bones) return bones.error();
  if (Status s = formats::checkSceneScript(*script, bones->names(), bones->placementNames()); !s) return s;
  c.info(std::to_string(bones->meshes.size()) + " bones in " + formatSeconds(clock.seconds()) + "; " +
         std::to_string(script->steps.size()) + " steps" + (cli.headless ? ", headless" : ""));

  auto result =
      scene_app::runScene(std::move(*bones), *script, options, [&](const std::string& line) { c.info(line); });
  if (!result) return result.error();
  size_t failed = 0;
  std::string first_failure;
  for (const scene::CheckOutcome& o : result->outcomes) {
    c.info((o.passed ? "check holds: " : "CHECK FAILS: ") + o.message);
    if (!o.passed && failed++ == 0) first_failure = o.message;
  }
  if (failed > 0)
    return checkFailed(cli.script + ": " + std::to_string(failed) + " of " + std::to_string(result->outcomes.size()) +
                       " checks fail; the first: " + first_failure);
  c.info(cli.script + ": " + std::to_string(result->outcomes.size()) + " checks hold, " +
         std::to_string(result->screenshots.size()) + " screenshots in " + options.output.string());
  return {};
}

}  // namespace

void addRunCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<RunCliOptions>();
  CLI::App* command =
      cli.add_subcommand("run",
                         "Run a scene script (.scene.yaml): a demo or lesson in a window, or headless with its checks "
                         "(exit 0: every check holds, 3: one fails, 2: a bad script)");
  command->add_option("script", options->script, "the scene script, e.g. config/scenes/knee-tour.scene.yaml")
      ->required();
  command->add_option("-o,--output", options->output,
                      "folder for screenshots and saved placements (default osteon-out/SCRIPT-NAME)");
  command->add_flag("--headless", options->headless,
                    "as fast as it can, no waits, screenshots written (under Xvfb without a display)");
  addDisplayOptions(*command, options->display);
  addKeyOption(*command, context, "--smooth", "mesh.smoothing", "taubin, laplacian or none (label volumes)");
  addKeyOption(*command, context, "--simplify", "mesh.simplify_ratio", "keep this fraction of the triangles");
  command->callback([&body, options] { body = [options](RunContext& c) { return runRun(c, *options); }; });
}

}  // namespace osteon::app
