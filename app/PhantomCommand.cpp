// osteon phantom: writes the built-in knee CT phantom, its truth labels and seeds.

#include <algorithm>
#include <sstream>

#include "Command.h"
#include "VolumeLoading.h"
#include "common/Text.h"
#include "formats/MarkupsJson.h"
#include "formats/PlacementsFile.h"
#include "io/LabelVolumeIO.h"
#include "io/VolumeIO.h"

namespace osteon::app {
namespace {

// What each --variant models, as the config keys it sets.
struct Variant {
  std::string name;
  std::vector<std::pair<std::string, std::string>> keys;
};
const std::vector<Variant>& variants() {
  static const std::vector<Variant> kVariants = {
      {"thin-cortex", {{"phantom.cortex_thickness_scale", "0.4"}}},
      {"broken-cortex", {{"phantom.cortex_gap_fraction", "0.15"}}},
      {"low-dose", {{"phantom.cortex_hu_scale", "0.35"}, {"phantom.noise_sigma_hu", "60"}}},
      {"contrast-vessel", {{"phantom.contrast_vessel", "true"}}}};
  return kVariants;
}

struct PhantomOptions {
  std::string output_dir = "osteon-out";
  std::string name = "knee";
};

Status runPhantom(RunContext& context, const PhantomOptions& options) {
  const phantom::PhantomParams& params = context.params.phantom;
  std::ostringstream description;
  description << params;
  context.console.detail(description.str());

  Stopwatch clock;
  auto made = phantom::makeKneePhantom(params, context.console.progressBar());
  context.console.endProgress();
  if (!made) return made.error();
  const double make_seconds = clock.seconds();

  const std::filesystem::path dir(options.output_dir);
  const std::filesystem::path ct_path = dir / (options.name + ".nrrd");
  const std::filesystem::path truth_path = dir / (options.name + "-truth.seg.nrrd");
  const std::filesystem::path seeds_path = dir / (options.name + "-seeds.mrk.json");
  const std::filesystem::path interior_path = dir / (options.name + "-seeds-interior.mrk.json");
  Stopwatch write_clock;
  if (Status s = io::writeCtVolume(made->ct, ct_path); !s) return s;
  if (Status s = io::writeLabelVolume(made->truth, truth_path); !s) return s;
  if (Status s = formats::writeSeeds(made->seeds, seeds_path); !s) return s;
  if (Status s = formats::writeSeeds(made->interior_seeds, interior_path); !s) return s;
  const std::filesystem::path reduction_path = dir / (options.name + "-reduction.scene.json");
  if (!made->reductions.empty()) {
    std::vector<formats::BonePlacement> reductions;
    for (const phantom::FragmentReduction& r : made->reductions) reductions.push_back({r.name, r.pose});
    if (Status s = formats::writePlacements(reductions, reduction_path); !s) return s;
  }

  Console& c = context.console;
  c.info("knee phantom: " + describeGeometry(made->ct.geometry));
  c.info("generated in " + formatSeconds(make_seconds) + ", written in " + formatSeconds(write_clock.seconds()));
  c.info("bones:\n" + describeLabels(made->truth));
  c.info("wrote " + describeWrittenFile(ct_path));
  c.info("wrote " + describeWrittenFile(truth_path));
  size_t seed_count = 0;
  for (const BoneSeeds& b : made->seeds) seed_count += b.points_lps_mm.size();
  c.info("wrote " + describeWrittenFile(seeds_path) + ", " + std::to_string(seed_count) + " seeds on the cortex");
  c.info("wrote " + describeWrittenFile(interior_path) + ", one seed per bone at its deepest point");
  if (!made->reductions.empty())
    c.info("wrote " + describeWrittenFile(reduction_path) +
           ", each fragment's truth reduction (osteon view --scene puts them back)");
  return {};
}

}  // namespace

void addPhantomCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<PhantomOptions>();
  CLI::App* command = cli.add_subcommand(
      "phantom",
      "Write the built-in synthetic knee CT (.nrrd), its truth labels (.seg.nrrd) and seeds (.mrk.json: on the "
      "cortex, and one per bone at its deepest point)");
  command->add_option("-o,--output", options->output_dir, "output folder")->capture_default_str();
  command->add_option("--name", options->name, "file name prefix")->capture_default_str();
  addKeyOption(*command, context, "--seed", "phantom.seed", "random seed");
  addKeyOption(*command, context, "--size", "phantom.size", "voxels X,Y,Z");
  addKeyOption(*command, context, "--spacing", "phantom.spacing_mm", "voxel spacing X,Y,Z in mm");
  addKeyOption(*command, context, "--noise", "phantom.noise_sigma_hu", "noise sigma in HU");
  addKeyOption(*command, context, "--legs", "phantom.legs", "1: a right knee; 2: both knees side by side");
  std::vector<std::string> variant_names;
  for (const Variant& v : variants()) variant_names.push_back(v.name);
  command
      ->add_option_function<std::vector<std::string>>(
          "--variant",
          [&context](const std::vector<std::string>& chosen) {
            for (const std::string& name : chosen) {
              const auto v = std::find_if(variants().begin(), variants().end(),
                                          [&](const Variant& known) { return known.name == name; });
              if (v == variants().end()) continue;  // refused by the check below
              for (const auto& [key, value] : v->keys)
                context.option_overrides.emplace_back(key, value, "--variant " + name);
            }
          },
          "what real scans do to bone: " + join(variant_names, ", ") + " (comma list)")
      ->delimiter(',')
      ->check(CLI::IsMember(variant_names));
  command->add_flag_function(
      "--fracture",
      [&context](int64_t) { context.option_overrides.emplace_back("phantom.fracture", "true", "--fracture"); },
      "a tibial plateau fracture (config key phantom.fracture): two displaced fragments with their own truth labels "
      "and seeds, and each one's truth reduction in NAME-reduction.scene.json");
  command->callback([&body, options] { body = [options](RunContext& c) { return runPhantom(c, *options); }; });
}

}  // namespace osteon::app
