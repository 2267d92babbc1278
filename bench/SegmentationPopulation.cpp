// Segmentation over populations of labelled cases: every case of each data set
// from its interior seeds (one click per bone at its deepest point), each bone's
// Dice against the reference, and the data set's median, 10th percentile and mean.
//
//   build/bench/segmentation_population [--method paper|watershed] [--merge-ratio R]
//       [--thresholds fixed|scan|auto] [--edge-trim-depth MM] [--working-spacing MM] [--hu-scale F] [--hu-offset HU]
//       [--noise SIGMA_HU] [--noise-seed N]
//       [--json FILE] DATA_SET_OR_CASE...
//
// The perturbations (--hu-scale, --hu-offset, --noise: Gaussian, seeded) change the
// CT before it is segmented, as scanners and protocols differ; the seeds and the
// reference stay as they are.
//
// A data set is a folder of case folders (../shared/data/ct-head-neck-mandible-30)
// or one case (../shared/data/ct-abdomen-3mm-reference-labels); see ReferenceCase.h.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "evaluation/Perturbations.h"
#include "evaluation/ReferenceCase.h"
#include "segmentation/Segmenter.h"

using namespace osteon;

namespace {

struct Options {
  segmentation::SegmentationParams params;
  double hu_scale = 1.0, hu_offset = 0.0, noise_sigma = 0.0;
  unsigned noise_seed = 1;
  std::string json_path;
  std::vector<std::string> sets;
};

int usage(const char* why) {
  std::cerr << "segmentation_population: " << why
            << "\nusage: segmentation_population [--method paper|watershed] [--merge-ratio R] [--thresholds MODE]\n"
               "       [--edge-trim-depth MM] [--working-spacing MM]\n"
               "       [--hu-scale F] [--hu-offset HU] [--noise SIGMA_HU] [--noise-seed N] [--json FILE] "
               "DATA_SET_OR_CASE...\n";
  return 2;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

// The options into `o`; a non-zero return is a usage error's exit code.
int readOptions(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--method" && i + 1 < argc) {
      auto m = segmentation::parseSegmentationMethod(argv[++i]);
      if (!m) return usage(m.error().message.c_str());
      o.params.method = *m;
    } else if (a == "--merge-ratio" && i + 1 < argc) {
      o.params.structure_merge_ratio = std::atof(argv[++i]);
    } else if (a == "--thresholds" && i + 1 < argc) {
      auto m = segmentation::parseThresholdMode(argv[++i]);
      if (!m) return usage(m.error().message.c_str());
      o.params.thresholds = *m;
    } else if (a == "--thickness-weight" && i + 1 < argc) {
      o.params.split_thickness_weight = std::atof(argv[++i]);
    } else if (a == "--edge-trim-depth" && i + 1 < argc) {
      o.params.edge_trim_depth_mm = std::atof(argv[++i]);
    } else if (a == "--working-spacing" && i + 1 < argc) {
      o.params.working_spacing_mm = std::atof(argv[++i]);
    } else if (a == "--hu-scale" && i + 1 < argc) {
      o.hu_scale = std::atof(argv[++i]);
    } else if (a == "--hu-offset" && i + 1 < argc) {
      o.hu_offset = std::atof(argv[++i]);
    } else if (a == "--noise" && i + 1 < argc) {
      o.noise_sigma = std::atof(argv[++i]);
    } else if (a == "--noise-seed" && i + 1 < argc) {
      o.noise_seed = static_cast<unsigned>(std::atoi(argv[++i]));
    } else if (a == "--json" && i + 1 < argc) {
      o.json_path = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else {
      o.sets.push_back(a);
    }
  }
  if (o.sets.empty()) return usage("name at least one data set or case");
  if (Status s = segmentation::validate(o.params); !s) return usage(s.error().message.c_str());
  return 0;
}

// One case segmented from its interior seeds: each bone's Dice printed and added to
// `all` (a refused case counts 0 for each of its bones); the case's JSON.
Expected<std::string> runCase(const std::filesystem::path& folder, const Options& o, std::vector<double>& all) {
  auto reference = evaluation::readReferenceCase(folder);
  if (!reference) return reference.error();
  evaluation::changeIntensities(reference->ct, o.hu_scale, o.hu_offset, o.noise_sigma, o.noise_seed);
  const auto start = std::chrono::steady_clock::now();
  auto prepared = segmentation::prepareCt(reference->ct, o.params);
  auto result = prepared ? segmentation::segmentFromSeeds(*prepared, reference->interior_seeds, o.params)
                         : Expected<segmentation::SegmentationResult>(prepared.error());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string json = jsonString(reference->name) + ": {";
  if (!result) {
    std::printf("%-12s %-18s refused: %s\n", reference->name.c_str(), "-", result.error().message.c_str());
    all.insert(all.end(), reference->interior_seeds.size(), 0.0);
    return json + "\"refused\": " + jsonString(result.error().message) + "}";
  }
  const std::map<std::string, double> dice = evaluation::boneDice(*reference, result->labels);
  bool first = true;
  for (const auto& bone : result->bones) {
    const auto d = dice.find(bone.name);
    if (d == dice.end()) continue;
    all.push_back(d->second);
    int64_t ref_voxels = 0;
    const int value = reference->value.at(bone.name);
    for (int16_t l : reference->labels.voxels) ref_voxels += l == value;
    std::printf("%-12s %-18s dice %.3f  voxels %8lld  reference %8lld  %5.1f s\n", reference->name.c_str(),
                bone.name.c_str(), d->second, static_cast<long long>(bone.voxels), static_cast<long long>(ref_voxels),
                seconds);
    json += std::string(first ? "" : ", ") + jsonString(bone.name) + ": " + std::to_string(d->second);
    first = false;
  }
  const double non_bone = evaluation::nonBoneShare(*reference, result->labels.image);
  std::printf("%-12s %-18s non-bone share %.2f %%\n", reference->name.c_str(), "", 100 * non_bone);
  json += std::string(first ? "" : ", ") + "\"non_bone_share\": " + std::to_string(non_bone) + "}";
  std::fflush(stdout);
  return json;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (int code = readOptions(argc, argv, o)) return code;
  std::string json = "{\"method\": " + jsonString(segmentation::toString(o.params.method)) + ", \"sets\": [";
  for (size_t si = 0; si < o.sets.size(); ++si) {
    const std::vector<std::filesystem::path> cases = evaluation::caseFolders(o.sets[si]);
    if (cases.empty()) {
      std::cerr << "segmentation_population: " << o.sets[si] << ": no case folder (with ct.nii.gz) there\n";
      return 2;
    }
    std::vector<double> all;
    json += std::string(si ? ", " : "") + "{\"set\": " + jsonString(o.sets[si]) + ", \"cases\": {";
    for (size_t ci = 0; ci < cases.size(); ++ci) {
      auto case_json = runCase(cases[ci], o, all);
      if (!case_json) {
        std::cerr << "segmentation_population: " << case_json.error().message << "\n";
        return 2;
      }
      json += std::string(ci ? ", " : "") + *case_json;
    }
    const double median = evaluation::percentile(all, 50), p10 = evaluation::percentile(all, 10);
    double mean = 0;
    for (double d : all) mean += d / static_cast<double>(all.size());
    std::printf("== %s: %zu bones in %zu cases: median %.3f, 10th percentile %.3f, mean %.3f\n", o.sets[si].c_str(),
                all.size(), cases.size(), median, p10, mean);
    json += "}, \"median\": " + std::to_string(median) + ", \"p10\": " + std::to_string(p10) +
            ", \"mean\": " + std::to_string(mean) + "}";
  }
  json += "]}\n";
  if (!o.json_path.empty()) std::ofstream(o.json_path) << json;
  return 0;
}
