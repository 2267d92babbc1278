// The perturbation suite: every shared labelled case segmented as it is and as
// other scans would show it (evaluation/Perturbations.h), from its interior seeds.
// For each bone, its Dice unperturbed and its minimum over the perturbations;
// whether it holds 0.9 × its unperturbed Dice in every one; and every run where
// a bone fell below 0.5 without a warning naming it (a silent failure).
//
//   build/bench/segmentation_perturbations [--method paper|watershed] [--json FILE] [--only NAME_PREFIX]
//       [--verbose] [--write-cases DIR] DATA_SET_OR_CASE...
//
// --write-cases writes each perturbed case as a case folder of its own
// (DIR/CASE-PERTURBATION), for segmentation_population or osteon segment.
//
// The perturbations: HU × 0.9 and × 1.1, HU ± 50, noise at the scan's own σ
// (two draws), the seeds moved to other points ≥ 2 mm inside their bones (three
// draws), resampled to 0.7, 1, 1.5 and 3 mm (the bones' box and 20 mm around it),
// and each half of the scan along its slices.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluation/Perturbations.h"
#include "evaluation/ReferenceCase.h"
#include "formats/MarkupsJson.h"
#include "io/VolumeIO.h"
#include "segmentation/Segmenter.h"

using namespace osteon;
using evaluation::ReferenceCase;

namespace {

struct Perturbation {
  std::string name;
  std::function<ReferenceCase(const ReferenceCase&)> apply;
};

std::vector<Perturbation> suite() {
  std::vector<Perturbation> all;
  auto intensity = [](double scale, double offset) {
    return [=](const ReferenceCase& c) {
      ReferenceCase out = c;
      evaluation::changeIntensities(out.ct, scale, offset);
      return out;
    };
  };
  all.push_back({"HU x 0.9", intensity(0.9, 0)});
  all.push_back({"HU x 1.1", intensity(1.1, 0)});
  all.push_back({"HU + 50", intensity(1, 50)});
  all.push_back({"HU - 50", intensity(1, -50)});
  for (unsigned draw : {1u, 2u})
    all.push_back({"noise at the scan's sigma #" + std::to_string(draw), [draw](const ReferenceCase& c) {
                     ReferenceCase out = c;
                     evaluation::changeIntensities(out.ct, 1, 0, evaluation::noiseSigmaHu(c.ct), draw);
                     return out;
                   }});
  for (unsigned draw : {1u, 2u, 3u})
    all.push_back({"seeds moved #" + std::to_string(draw),
                   [draw](const ReferenceCase& c) { return evaluation::withSeedsMoved(c, 2.0, 2.0, draw); }});
  for (double mm : {0.7, 1.0, 1.5, 3.0})
    all.push_back({"resampled " + std::to_string(mm).substr(0, 3) + " mm",
                   [mm](const ReferenceCase& c) { return evaluation::resampledAroundBones(c, mm, 20.0); }});
  all.push_back({"lower half", [](const ReferenceCase& c) { return evaluation::croppedToHalf(c, 2, false); }});
  all.push_back({"upper half", [](const ReferenceCase& c) { return evaluation::croppedToHalf(c, 2, true); }});
  return all;
}

struct Run {
  std::map<std::string, double> dice;  // by bone; a bone the run left out is absent
  std::vector<std::string> warnings;
  std::string refused;  // the error, when the run wrote nothing
};

Run segment(const ReferenceCase& c, const segmentation::SegmentationParams& params) {
  Run run;
  auto prepared = segmentation::prepareCt(c.ct, params);
  auto result = prepared ? segmentation::segmentFromSeeds(*prepared, c.interior_seeds, params)
                         : Expected<segmentation::SegmentationResult>(prepared.error());
  if (!result) {
    run.refused = result.error().message;
    for (const BoneSeeds& bone : c.interior_seeds) run.dice[bone.name] = 0.0;
    return run;
  }
  run.dice = evaluation::boneDice(c, result->labels);
  run.warnings = result->warnings;
  return run;
}

bool warnedAbout(const Run& run, const std::string& bone) {
  if (!run.refused.empty()) return true;  // an error names what went wrong and writes nothing
  for (const std::string& w : run.warnings)
    if (w.find("'" + bone + "'") != std::string::npos) return true;
  return false;
}

// The perturbed case as a case folder of its own (DIR/CASE-PERTURBATION), so
// segmentation_population and osteon segment can be run on it.
Status writeCase(const ReferenceCase& c, const std::filesystem::path& from, const std::filesystem::path& dir,
                 const std::string& perturbation) {
  std::string name = c.name + "-" + perturbation;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-') ch = '_';
  const std::filesystem::path out = dir / name;
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) return badInput(out.string() + ": cannot create the folder (" + error.message() + ")");
  CtVolume labels(c.labels.geometry);
  labels.voxels = c.labels.voxels;
  if (Status s = io::writeCtVolume(c.ct, out / "ct.nii.gz"); !s) return s;
  if (Status s = io::writeCtVolume(labels, out / "labels.nii.gz"); !s) return s;
  if (Status s = formats::writeSeeds(c.interior_seeds, out / "seeds-interior.mrk.json"); !s) return s;
  std::filesystem::copy_file(from / "labels.tsv", out / "labels.tsv", std::filesystem::copy_options::overwrite_existing,
                             error);
  if (error) return badInput((from / "labels.tsv").string() + ": cannot copy (" + error.message() + ")");
  return {};
}

int usage(const std::string& why) {
  std::cerr << "segmentation_perturbations: " << why
            << "\nusage: segmentation_perturbations [--method paper|watershed] [--json FILE] [--only NAME_PREFIX] "
               "[--verbose]\n"
               "       [--write-cases DIR] DATA_SET_OR_CASE...\n";
  return 2;
}

struct Options {
  segmentation::SegmentationParams params;
  std::string json_path, only, write_dir;
  bool verbose = false;
  std::vector<std::string> sets;
};

// The options into `o`; a non-zero return is a usage error's exit code.
int readOptions(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--method" && i + 1 < argc) {
      auto m = segmentation::parseSegmentationMethod(argv[++i]);
      if (!m) return usage(m.error().message);
      o.params.method = *m;
    } else if (a == "--json" && i + 1 < argc) {
      o.json_path = argv[++i];
    } else if (a == "--only" && i + 1 < argc) {
      o.only = argv[++i];
    } else if (a == "--write-cases" && i + 1 < argc) {
      o.write_dir = argv[++i];
    } else if (a == "--verbose") {
      o.verbose = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else {
      o.sets.push_back(a);
    }
  }
  if (o.sets.empty()) return usage("name at least one data set or case");
  return 0;
}

// What the suite found so far: bones, those that held, silent failures, every
// bone's Dice under each perturbation.
struct Tally {
  int bones = 0, holding = 0, silent = 0;
  std::map<std::string, std::vector<double>> under;
};

// One perturbed run's Dice into the tally and each bone's lowest so far; a bone
// below 0.5 with no warning about it is a silent failure.
void count(const ReferenceCase& reference, const Perturbation& p, const Run& run, bool verbose,
           std::map<std::string, std::pair<double, std::string>>& lowest, Tally& tally) {
  if (verbose) {
    std::printf("%-12s under '%s':%s\n", reference.name.c_str(), p.name.c_str(),
                run.refused.empty() ? "" : (" refused: " + run.refused).c_str());
    for (const auto& [bone, d] : run.dice) std::printf("    %-18s %.3f\n", bone.c_str(), d);
    for (const std::string& w : run.warnings) std::printf("    warning: %s\n", w.c_str());
  }
  for (const auto& [bone, d] : run.dice) {
    tally.under[p.name].push_back(d);
    auto at = lowest.find(bone);
    if (at != lowest.end() && d < at->second.first) at->second = {d, p.name};
    if (d < 0.5 && !warnedAbout(run, bone)) {
      ++tally.silent;
      std::printf("%-12s %-18s SILENT %.3f under '%s'\n", reference.name.c_str(), bone.c_str(), d, p.name.c_str());
    }
  }
  std::fflush(stdout);
}

// One case under every perturbation: each bone's lowest Dice against its own, into
// the tally and the JSON. A non-zero return is the exit code of a failure.
int runCase(const std::filesystem::path& folder, const std::vector<Perturbation>& perturbations, const Options& o,
            Tally& tally, nlohmann::json& json) {
  auto reference = evaluation::readReferenceCase(folder);
  if (!reference) return usage(reference.error().message);
  const Run base = segment(*reference, o.params);
  std::map<std::string, std::pair<double, std::string>> lowest;  // by bone: Dice and the perturbation
  for (const auto& [bone, d] : base.dice) lowest[bone] = {d, "none"};
  for (const Perturbation& p : perturbations) {
    const ReferenceCase changed = p.apply(*reference);
    if (!o.write_dir.empty()) {
      if (Status s = writeCase(changed, folder, o.write_dir, p.name); !s) return usage(s.error().message);
    }
    count(*reference, p, segment(changed, o.params), o.verbose, lowest, tally);
  }
  for (const auto& [bone, d] : base.dice) {
    const auto& [least, where] = lowest[bone];
    const bool holds = least >= 0.9 * d;
    ++tally.bones;
    tally.holding += holds;
    std::printf("%-12s %-18s dice %.3f  minimum %.3f (%s)%s\n", reference->name.c_str(), bone.c_str(), d, least,
                where.c_str(), holds ? "" : "  below 0.9 x");
    json["bones"].push_back(
        {{"case", reference->name}, {"bone", bone}, {"dice", d}, {"minimum", least}, {"at", where}});
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (int code = readOptions(argc, argv, o)) return code;
  std::vector<Perturbation> perturbations = suite();
  if (!o.only.empty()) {
    perturbations.erase(std::remove_if(perturbations.begin(), perturbations.end(),
                                       [&](const Perturbation& p) { return p.name.rfind(o.only, 0) != 0; }),
                        perturbations.end());
    if (perturbations.empty()) return usage("--only " + o.only + ": no perturbation's name starts so");
  }
  Tally tally;
  nlohmann::json json = {{"method", segmentation::toString(o.params.method)}, {"bones", nlohmann::json::array()}};
  for (const std::string& set : o.sets)
    for (const std::filesystem::path& folder : evaluation::caseFolders(set))
      if (int code = runCase(folder, perturbations, o, tally, json)) return code;
  for (const Perturbation& p : perturbations) {
    const std::vector<double>& d = tally.under[p.name];
    if (d.empty()) continue;
    double mean = 0;
    for (double x : d) mean += x / static_cast<double>(d.size());
    std::printf("under '%s': median %.3f, 10th percentile %.3f, mean %.3f over %zu bones\n", p.name.c_str(),
                evaluation::percentile(d, 50), evaluation::percentile(d, 10), mean, d.size());
  }
  std::printf("== %d bones: %d hold 0.9 x their unperturbed Dice under all %zu perturbations; %d silent failures\n",
              tally.bones, tally.holding, perturbations.size(), tally.silent);
  json["holding"] = tally.holding;
  json["silent_failures"] = tally.silent;
  if (!o.json_path.empty()) std::ofstream(o.json_path) << json.dump(1) << "\n";
  return 0;
}
