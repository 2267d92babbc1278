// osteon info: what a CT volume, DICOM folder or label volume holds.

#include <algorithm>
#include <cstdio>

#include "Command.h"
#include "VolumeLoading.h"

namespace osteon::app {
namespace {

struct InfoOptions {
  std::string input;
  std::string series;
  bool labels = false;
};

Status runInfo(RunContext& context, const InfoOptions& options) {
  Console& c = context.console;
  if (options.labels || looksLikeLabelFile(options.input)) {
    auto labels = loadLabels(context, options.input);
    if (!labels) return labels.error();
    c.info(options.input + ": label volume, " + std::to_string(labels->table.labels.size()) + " labels");
    c.info(describeGeometry(labels->image.geometry));
    c.info(describeLabels(*labels));
    return {};
  }
  context.params.read.series_uid = options.series;
  auto loaded = loadCt(context, options.input);
  if (!loaded) return loaded.error();
  const CtVolume& v = loaded->volume;
  c.info(options.input + ": " + loaded->format + (loaded->modality.empty() ? "" : ", modality " + loaded->modality));
  c.info(describeGeometry(v.geometry));
  const auto [lo, hi] = std::minmax_element(v.voxels.begin(), v.voxels.end());
  double sum = 0;
  for (int16_t x : v.voxels) sum += x;
  char line[160];
  std::snprintf(line, sizeof line, "HU min %d, max %d, mean %.1f", int(*lo), int(*hi), sum / v.voxels.size());
  c.info(line);
  if (!loaded->series_uid.empty())
    c.info("series " + loaded->series_uid + ", " + std::to_string(v.geometry.size[2]) + " slices, grouped by " +
           loaded->series_grouping);
  if (loaded->series.size() > 1) {
    c.info("series in this folder (largest first):");
    for (const io::DicomSeriesSummary& s : loaded->series)
      c.info("  " + s.uid + "  " + std::to_string(s.slice_count) + " slices, " + s.modality +
             (s.description.empty() ? "" : ", " + s.description));
  }
  return {};
}

}  // namespace

void addInfoCommand(CLI::App& cli, RunContext& /*context*/, CommandBody& body) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = cli.add_subcommand("info", "Describe a CT volume, a DICOM folder or a label volume");
  command->add_option("input", options->input, "DICOM folder or .nrrd/.nhdr/.nii/.nii.gz/.mha/.mhd/.seg.nrrd file")
      ->required();
  command->add_option("--series", options->series, "SeriesInstanceUID to read from a folder with several series");
  command->add_flag("--labels", options->labels, "read the input as a label volume");
  command->callback([&body, options] { body = [options](RunContext& c) { return runInfo(c, *options); }; });
}

}  // namespace osteon::app
