// The click budget: how many corrections a simulated user needs until each bone
// is right (evaluation/ClickBudget.h has the protocol).
//
//   build/bench/click_budget [--method paper|watershed] [--clicks K] [--goal DICE] [--json FILE]
//       (CT LABELS.nii.gz LABELS.tsv | DATA_SET_OR_CASE...)
//
// Prints, per case, {"bones": {NAME: [dice_after_0, dice_after_1, ...]}, "final": {...},
// "actions": [...]}, the actions as studio script steps; one case alone is the
// whole output, several are {"cases": {CASE: ...}}. What it does goes to stderr.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "evaluation/ClickBudget.h"
#include "evaluation/ReferenceCase.h"
#include "formats/StudioScript.h"

using namespace osteon;
using nlohmann::json;

namespace {

int usage(const std::string& why) {
  std::cerr << "click_budget: " << why
            << "\nusage: click_budget [--method paper|watershed] [--clicks K] [--goal DICE] [--json FILE]\n"
               "       (CT LABELS.nii.gz LABELS.tsv | DATA_SET_OR_CASE...)\n";
  return 2;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

json caseJson(const evaluation::ClickBudgetResult& r) {
  json actions = json::array();
  for (const evaluation::SimulatedCorrection& c : r.corrections)
    actions.push_back({{"bone", c.bone},
                       {"region", c.missed ? "missed" : "wrongly labelled"},
                       {"region_voxels", c.region_voxels},
                       {"steps", json::parse(formats::formatStudioScript(c.actions))["steps"]},
                       {"said", c.said},
                       {"dice_before", c.dice_before},
                       {"dice_after", c.dice_after}});
  return {{"bones", r.dice}, {"final", r.final_dice}, {"actions", actions}};
}

void printSummary(const std::string& name, const evaluation::ClickBudgetResult& r, double goal) {
  int at_goal = 0;
  for (const auto& [bone, dice] : r.dice) {
    std::fprintf(stderr, "%-12s %-18s", name.c_str(), bone.c_str());
    for (double d : dice) std::fprintf(stderr, " %.3f", d);
    std::fprintf(stderr, "  final %.3f\n", r.final_dice.at(bone));
    at_goal += r.final_dice.at(bone) >= goal;
  }
  std::fprintf(stderr, "== %s: %d of %zu bones at %.2f or above after %zu corrections\n", name.c_str(), at_goal,
               r.dice.size(), goal, r.corrections.size());
}

}  // namespace

int main(int argc, char** argv) {
  segmentation::SegmentationParams params;
  evaluation::ClickBudgetOptions options;
  std::string method = segmentation::toString(params.method), json_path;
  std::vector<std::string> inputs;
  CLI::App cli("Corrections until each bone is right, by a simulated studio user (docs/benchmarks.md)", "click_budget");
  cli.add_option("--method", method, "paper or watershed")->capture_default_str();
  cli.add_option("--clicks", options.corrections_per_bone, "corrections per bone at most")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cli.add_option("--goal", options.goal_dice, "a bone at this Dice gets no more")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cli.add_option("--json", json_path, "also write the JSON here");
  cli.add_option("inputs", inputs, "CT LABELS.nii.gz LABELS.tsv, or data sets and case folders")->required();
  CLI11_PARSE(cli, argc, argv);
  auto m = segmentation::parseSegmentationMethod(method);
  if (!m) return usage(m.error().message);
  params.method = *m;
  if (Status s = segmentation::validate(params); !s) return usage(s.error().message);

  const bool files = inputs.size() == 3 && endsWith(inputs[2], ".tsv");
  std::vector<std::filesystem::path> cases;
  if (!files)
    for (const std::string& input : inputs) {
      const auto found = evaluation::caseFolders(input);
      if (found.empty()) return usage(input + ": no case folder (with ct.nii.gz) there");
      cases.insert(cases.end(), found.begin(), found.end());
    }
  const size_t count = files ? 1 : cases.size();
  json out = json::object();
  for (size_t i = 0; i < count; ++i) {
    auto reference = files ? evaluation::readReferenceCase(inputs[0], inputs[1], inputs[2])
                           : evaluation::readReferenceCase(cases[i]);
    if (!reference) {
      std::cerr << "click_budget: " << reference.error().message << "\n";
      return 1;
    }
    std::cerr << "click_budget: " << reference->name << "\n";
    auto result = evaluation::runClickBudget(*reference, params, options);
    if (!result) {
      std::cerr << "click_budget: " << reference->name << ": " << result.error().message << "\n";
      return 1;
    }
    printSummary(reference->name, *result, options.goal_dice);
    out[reference->name] = caseJson(*result);
  }
  const json whole = count == 1 ? out.begin().value() : json{{"cases", out}};
  std::cout << whole.dump(1) << "\n";
  if (!json_path.empty()) std::ofstream(json_path) << whole.dump(1) << "\n";
  return 0;
}
