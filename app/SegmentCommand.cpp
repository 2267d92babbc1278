// osteon segment: a CT to a labelled volume of separate, filled bones.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "Command.h"
#include "VolumeLoading.h"
#include "common/Text.h"
#include "formats/MarkupsJson.h"
#include "io/LabelVolumeIO.h"
#include "io/VolumeIO.h"
#include "segmentation/BoundaryConfidence.h"
#include "segmentation/Segmenter.h"

namespace osteon::app {
namespace {

// A bone's confidence as the summary and the label file's tag give it: "0.973".
std::string scoreText(double score) { return formatNumber(std::round(score * 1000) / 1000); }

struct SegmentOptions {
  std::string input;
  std::string output;
  std::string seeds_file;
  std::vector<std::string> seeds;  // NAME:X,Y,Z
  bool automatic = false;
  std::string series;
  std::string confidence;  // where the per-voxel confidence volume goes; empty = none
};

// "tibia:12.5,-3,40" → a seed of bone "tibia" at LPS (12.5, -3, 40) mm.
Status addSeedOption(const std::string& text, std::vector<BoneSeeds>& bones) {
  const auto bad = [&] { return badInput("--seed '" + text + "': expected NAME:X,Y,Z with X, Y, Z in LPS mm"); };
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) return bad();
  const std::string name = text.substr(0, colon);
  const auto numbers = parseNumbers(text.substr(colon + 1), ',');
  if (!numbers || numbers->size() != 3 ||
      !std::all_of(numbers->begin(), numbers->end(), [](double v) { return std::isfinite(v); }))
    return bad();
  const std::vector<double>& xyz = *numbers;
  for (BoneSeeds& b : bones)
    if (b.name == name) {
      b.points_lps_mm.push_back({xyz[0], xyz[1], xyz[2]});
      return {};
    }
  bones.push_back({name, {{xyz[0], xyz[1], xyz[2]}}, std::nullopt});
  return {};
}

Expected<std::vector<BoneSeeds>> gatherSeeds(const SegmentOptions& options) {
  const int sources = !options.seeds_file.empty() + !options.seeds.empty() + options.automatic;
  if (sources == 0) return badInput("segment: give seeds with --seeds FILE or --seed NAME:X,Y,Z, or use --auto");
  if (sources > 1) return badInput("segment: use only one of --seeds, --seed and --auto");
  std::vector<BoneSeeds> bones;
  if (!options.seeds_file.empty()) return formats::readSeeds(options.seeds_file);
  for (const std::string& s : options.seeds)
    if (Status st = addSeedOption(s, bones); !st) return st.error();
  return bones;
}

std::string describeBone(const segmentation::BoneSummary& b) {
  char line[400];
  std::snprintf(line, sizeof line,
                "  %3d %-12s %10lld voxels %9.2f mL  box (%.1f, %.1f, %.1f)..(%.1f, %.1f, %.1f) mm  slices %lld-%lld "
                "(%lld)",
                int(b.label), b.name.c_str(), static_cast<long long>(b.voxels), b.volume_ml, b.min_lps_mm[0],
                b.min_lps_mm[1], b.min_lps_mm[2], b.max_lps_mm[0], b.max_lps_mm[1], b.max_lps_mm[2],
                static_cast<long long>(b.first_slice), static_cast<long long>(b.last_slice),
                static_cast<long long>(b.slices));
  return line;
}

Status runSegment(RunContext& context, const SegmentOptions& options) {
  Console& c = context.console;
  if (Status s = io::checkLabelOutputPath(options.output); !s) return s;
  if (!options.confidence.empty() && options.automatic)
    return badInput("segment: --confidence needs seeds (--seeds or --seed), not --auto");
  auto params = segmentationParams(context.params);
  if (!params) return params.error();
  auto seeds = gatherSeeds(options);
  if (!seeds) return seeds.error();

  context.params.read.series_uid = options.series;
  Stopwatch total;
  auto loaded = loadCt(context, options.input);
  if (!loaded) return loaded.error();
  c.info(options.input + ": " + describeGeometry(loaded->volume.geometry));
  std::ostringstream described;
  described << *params;
  c.detail(described.str());

  auto prepared = segmentation::prepareCt(loaded->volume, *params, c.progressBar());
  c.endProgress();
  if (!prepared) return prepared.error();
  loaded->volume = CtVolume();  // the smoothed copy is all that is needed from here

  auto result = options.automatic ? segmentation::segmentAutomatically(*prepared, *params, c.progressBar())
                                  : segmentation::segmentFromSeeds(*prepared, *seeds, *params, c.progressBar());
  c.endProgress();
  if (!result) return result.error();
  c.info("thresholds: bone " + std::to_string(result->bone_hu.lower) + ".." + std::to_string(result->bone_hu.upper) +
         " HU, cortical seeds from " + std::to_string(result->cortical_hu.lower) + " HU");
  for (const std::string& n : result->notes) c.info(n);
  for (const std::string& w : result->warnings) c.warning(w);
  for (const segmentation::StageTiming& t : result->timings) c.info("  " + t.stage + ": " + formatSeconds(t.seconds));
  if (options.automatic)
    c.info(std::to_string(result->candidate_seeds) + " automatic seeds grouped into " +
           std::to_string(result->bones.size()) + " bones");
  if (result->touching_groups > 0)
    c.info(std::to_string(result->touching_groups) + " group(s) of touching bones split, " +
           std::to_string(result->voxels_reassigned) + " voxels reassigned");
  if (result->dim_edge_voxels > 0)
    c.info(std::to_string(result->dim_edge_voxels) + " voxels below the bone threshold joined a bone at its dim edge");
  if (result->trimmed_edge_voxels > 0)
    c.info(std::to_string(result->trimmed_edge_voxels) +
           " outer voxels below their local half-maximum left their bone (the partial-volume layer)");
  std::optional<segmentation::BoundaryConfidence> confidence;
  if (!options.confidence.empty()) {
    c.info("confidence: segmenting again with the bone threshold lower and higher, and the seeds moved …");
    confidence = segmentation::boundaryConfidence(*prepared, *seeds, *params, *result);
    c.info("confidence: the threshold moved by " + std::to_string(confidence->delta_hu) + " HU each way");
    CtVolume percent(confidence->percent.geometry);
    percent.voxels.assign(confidence->percent.voxels.begin(), confidence->percent.voxels.end());
    if (Status s = io::writeCtVolume(percent, options.confidence); !s) return s;
    c.info("wrote " + describeWrittenFile(options.confidence) + ": each voxel's share of the " +
           std::to_string(confidence->runs) + " runs agreeing with its label, %");
    for (const auto& bone : confidence->bones)  // 3D Slicer shows segment tags; osteon view and the studio read them
      if (const LabelInfo* info = result->labels.table.findByName(bone.name))
        result->labels.table.tags[info->value].emplace_back("Osteon.Confidence", scoreText(bone.score));
  }
  if (Status s = io::writeLabelVolume(result->labels, options.output); !s) return s;
  c.info("bones:");
  for (const segmentation::BoneSummary& b : result->bones) {
    c.info(describeBone(b));
    if (!b.flags.empty()) c.info("      flags: " + join(b.flags, ", "));
    if (confidence)
      for (const auto& bone : confidence->bones)
        if (bone.name == b.name) c.info("      confidence " + scoreText(bone.score));
  }
  c.info("wrote " + describeWrittenFile(options.output) + "; " + formatSeconds(total.seconds()) + " in all");
  if (!result->failed_bones.empty())
    return partlyWritten(options.output + ": written without " + std::to_string(result->failed_bones.size()) +
                         " bone(s) whose seeds lie on no bone: " + join(result->failed_bones, ", "));
  return {};
}

}  // namespace

void addSegmentCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<SegmentOptions>();
  CLI::App* command = cli.add_subcommand("segment", "Segment a CT into separate, filled, labelled bones (.seg.nrrd)");
  command->add_option("input", options->input, "DICOM folder or .nrrd/.nii/.nii.gz/.mha CT volume")->required();
  command->add_option("-o,--output", options->output, "output label volume (.seg.nrrd or .nii.gz)")->required();
  command->add_option("--seeds", options->seeds_file, "seeds file (.mrk.json), one point list per bone");
  command->add_option("--seed", options->seeds, "a seed NAME:X,Y,Z in LPS mm; repeat for more seeds and bones");
  command->add_flag("--auto", options->automatic, "find seeds automatically and group them into bones");
  command->add_option("--series", options->series, "SeriesInstanceUID to read from a folder with several series");
  command->add_option("--confidence", options->confidence,
                      "also write each voxel's confidence (.nrrd/.nii.gz/.mha, 0-100 %): the share of the runs that "
                      "agree with its label - the bone threshold used, 10 % of its height above soft tissue below and "
                      "above it, each seed moved 5 and 10 mm within its bone (segmentation.confidence_*); each "
                      "bone's score goes into the summary and the label file (tag Osteon.Confidence)");
  command->add_option_function<std::string>(
      "--bone-hu",
      [&context](const std::string& value) {
        context.option_overrides.emplace_back("segmentation.bone_lower_hu", value, "--bone-hu");
        context.option_overrides.emplace_back("segmentation.thresholds", "fixed", "--bone-hu");
      },
      "lower bone threshold, HU, used as given, never replaced by the scan's own (config key "
      "segmentation.bone_lower_hu, with segmentation.thresholds fixed)");
  addKeyOption(*command, context, "--smoothing", "segmentation.smoothing.mode", "slice, volume or none");
  command->callback([&body, options] { body = [options](RunContext& c) { return runSegment(c, *options); }; });
}

}  // namespace osteon::app
