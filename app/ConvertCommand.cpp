// osteon convert: a CT volume or DICOM folder to .nrrd/.nii.gz/.mha, or a label
// volume between .seg.nrrd and .nii.gz, keeping geometry, names and colours.

#include "Command.h"
#include "VolumeLoading.h"
#include "io/LabelVolumeIO.h"
#include "io/VolumeIO.h"

namespace osteon::app {
namespace {

struct ConvertOptions {
  std::string input, output, series;
  bool labels = false;
};

Status runConvert(RunContext& context, const ConvertOptions& options) {
  Stopwatch clock;
  if (options.labels || looksLikeLabelFile(options.input)) {
    auto labels = loadLabels(context, options.input);
    if (!labels) return labels.error();
    if (Status s = io::writeLabelVolume(*labels, options.output); !s) return s;
  } else {
    context.params.read.series_uid = options.series;
    auto loaded = loadCt(context, options.input);
    if (!loaded) return loaded.error();
    if (Status s = io::writeCtVolume(loaded->volume, options.output); !s) return s;
  }
  context.console.info("wrote " + describeWrittenFile(options.output) + " in " + formatSeconds(clock.seconds()));
  return {};
}

}  // namespace

void addConvertCommand(CLI::App& cli, RunContext& /*context*/, CommandBody& body) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* command = cli.add_subcommand("convert", "Convert a CT volume or a label volume to another format");
  command->add_option("input", options->input, "DICOM folder, image file or label volume")->required();
  command->add_option("-o,--output", options->output, "output .nrrd/.nii/.nii.gz/.mha (labels: .seg.nrrd/.nii.gz)")
      ->required();
  command->add_option("--series", options->series, "SeriesInstanceUID to read from a folder with several series");
  command->add_flag("--labels", options->labels, "treat the input as a label volume");
  command->callback([&body, options] { body = [options](RunContext& c) { return runConvert(c, *options); }; });
}

}  // namespace osteon::app
