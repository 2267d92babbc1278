// osteon studio: the interactive segmentation's session, from CT to validated
// labels. For now it runs a studio script (--script) without a window: find
// seeds, accept them into bones, segment, correct, save.

#include "Command.h"
#include "VolumeLoading.h"
#include "formats/StudioScript.h"
#include "segmentation/Segmenter.h"
#include "studio/StudioSession.h"

namespace osteon::app {
namespace {

struct StudioOptions {
  std::string input;
  std::string script;
  std::string seeds;
};

Status runStudio(RunContext& context, const StudioOptions& options) {
  Console& c = context.console;
  if (options.script.empty())
    return badInput(
        "studio: the studio's window is not built yet; run a studio script with --script FILE "
        "(README: the studio)");
  auto script = formats::readStudioScript(options.script);  // a bad script is refused before any long work
  if (!script) return script.error();
  auto params = segmentationParams(context.params);
  if (!params) return params.error();
  Stopwatch total;
  auto loaded = loadCt(context, options.input);
  if (!loaded) return loaded.error();
  c.info(options.input + ": " + describeGeometry(loaded->volume.geometry));
  auto session = studio::StudioSession::open(loaded->volume, *params, c.progressBar());
  c.endProgress();
  if (!session) return session.error();
  loaded->volume = CtVolume();
  if (!options.seeds.empty()) {
    formats::StudioAction open{formats::StudioActionKind::OpenSeeds};
    open.path = options.seeds;
    auto opened = (*session)->perform(open);
    if (!opened) return opened.error();
    c.info(*opened);
  }
  const Status ran = studio::runStudioScript(
      **session, *script, options.script,
      [&](const std::string& line) {
        c.endProgress();
        c.info(line);
      },
      c.progressBar());
  c.endProgress();
  if (!ran) return ran;
  c.info(std::to_string(script->size()) + " steps in " + formatSeconds(total.seconds()));
  return {};
}

}  // namespace

void addStudioCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<StudioOptions>();
  CLI::App* command = cli.add_subcommand(
      "studio", "Validate seeds, segment and correct labels: runs a studio script (the window comes next)");
  command->add_option("input", options->input, "DICOM folder or .nrrd/.nii/.nii.gz/.mha CT volume")->required();
  command->add_option("--script", options->script, "studio script (.studio.json) to run, step by step");
  command->add_option("--seeds", options->seeds, "seeds (.mrk.json, with their states) to start from");
  command->callback([&body, options] { body = [options](RunContext& c) { return runStudio(c, *options); }; });
}

}  // namespace osteon::app
