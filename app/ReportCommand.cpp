// osteon report: the paper's Table 1 for a CT and its labels, as Markdown and JSON.

#include <cstdio>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "Command.h"
#include "VolumeLoading.h"
#include "common/TextFile.h"
#include "mesh/ReconstructionReport.h"

namespace osteon::app {
namespace {

struct ReportOptions {
  std::string ct, labels, truth;
  std::string markdown, json;
};

std::string pct(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f %%", v);
  return s;
}

std::string markdownOf(const mesh::ReconstructionReport& r, const std::string& ct, const std::string& labels) {
  std::ostringstream md;
  md << "# Reconstruction report\n\nCT `" << ct << "`, labels `" << labels << "`.\n\n"
     << "| surface | points | triangles | reduction |\n|---|---:|---:|---:|\n"
     << "| direct isosurfacing of the raw CT at " << r.iso_hu << " HU | " << r.direct.points << " | "
     << r.direct.triangles << " | |\n"
     << "| isosurfacing after segmentation (marching cubes of the labels) | " << r.segmented.points << " | "
     << r.segmented.triangles << " | " << pct(r.reduction_pct) << " |\n"
     << "| after smoothing and simplification | " << r.finished.points << " | " << r.finished.triangles << " | "
     << pct(r.finished_reduction_pct) << " |\n\n"
     << "Direct isosurfacing: " << r.direct_components << " connected components; " << r.direct_triangles_off_bone
     << " triangles (" << pct(r.direct.triangles ? 100.0 * r.direct_triangles_off_bone / r.direct.triangles : 0)
     << ") lie more than one voxel from any bone (table, noise, vessels).\n\n"
     << "| bone | triangles (MC) | triangles | components | watertight | Euler | volume mL | voxel mL | area mm² |\n"
     << "|---|---:|---:|---:|---|---:|---:|---:|---:|\n";
  for (const mesh::BoneReport& b : r.bones) {
    char row[400];
    std::snprintf(row, sizeof row, "| %s | %lld | %lld | %lld | %s | %lld | %.2f | %.2f | %.0f |\n", b.name.c_str(),
                  static_cast<long long>(b.raw.triangles), static_cast<long long>(b.finished.triangles),
                  static_cast<long long>(b.finished.components), b.finished.watertight() ? "yes" : "no",
                  static_cast<long long>(b.finished.euler_characteristic), b.finished.volume_ml, b.voxel_volume_ml,
                  b.finished.area_mm2);
    md << row;
  }
  bool any_truth = false;
  for (const mesh::BoneReport& b : r.bones) any_truth = any_truth || b.to_truth;
  if (any_truth) {
    md << "\nFinished meshes against the truth labels' surface (from each vertex, mm):\n\n"
       << "| bone | mean | 95th percentile | max |\n|---|---:|---:|---:|\n";
    for (const mesh::BoneReport& b : r.bones) {
      if (!b.to_truth) continue;
      char row[200];
      std::snprintf(row, sizeof row, "| %s | %.3f | %.3f | %.3f |\n", b.name.c_str(), b.to_truth->mean_mm,
                    b.to_truth->p95_mm, b.to_truth->max_mm);
      md << row;
    }
  }
  return md.str();
}

std::string jsonOf(const mesh::ReconstructionReport& r, const std::string& ct, const std::string& labels) {
  nlohmann::ordered_json j;
  j["ct"] = ct;
  j["labels"] = labels;
  j["direct"] = {{"iso_hu", r.iso_hu},
                 {"points", r.direct.points},
                 {"triangles", r.direct.triangles},
                 {"components", r.direct_components},
                 {"triangles_off_bone", r.direct_triangles_off_bone},
                 {"seconds", r.seconds_direct}};
  j["segmented"] = {
      {"points", r.segmented.points}, {"triangles", r.segmented.triangles}, {"reduction_pct", r.reduction_pct}};
  j["finished"] = {{"points", r.finished.points},
                   {"triangles", r.finished.triangles},
                   {"reduction_pct", r.finished_reduction_pct},
                   {"seconds", r.seconds_bones}};
  for (const mesh::BoneReport& b : r.bones) {
    j["bones"].push_back({{"name", b.name},
                          {"marching_cubes_triangles", b.raw.triangles},
                          {"triangles", b.finished.triangles},
                          {"components", b.finished.components},
                          {"watertight", b.finished.watertight()},
                          {"euler_characteristic", b.finished.euler_characteristic},
                          {"volume_ml", b.finished.volume_ml},
                          {"voxel_volume_ml", b.voxel_volume_ml},
                          {"area_mm2", b.finished.area_mm2}});
    if (b.to_truth)
      j["bones"].back()["to_truth_mm"] = {
          {"mean", b.to_truth->mean_mm}, {"p95", b.to_truth->p95_mm}, {"max", b.to_truth->max_mm}};
  }
  return j.dump(2) + "\n";
}

Status runReport(RunContext& context, const ReportOptions& options) {
  auto params = meshParams(context.params);
  if (!params) return params.error();
  auto ct = loadCt(context, options.ct);
  if (!ct) return ct.error();
  auto labels = loadLabels(context, options.labels);
  if (!labels) return labels.error();
  std::optional<LabelledVolume> truth;
  if (!options.truth.empty()) {
    auto loaded = loadLabels(context, options.truth);
    if (!loaded) return loaded.error();
    if (!loaded->image.geometry.sameGrid(labels->image.geometry))
      return badInput(options.truth + ": its grid is not that of " + options.labels +
                      " (size, spacing, origin or direction differ)");
    truth = std::move(*loaded);
  }
  auto report = mesh::makeReconstructionReport(ct->volume, *labels, static_cast<float>(context.params.report_iso_hu),
                                               *params, truth ? &*truth : nullptr);
  if (!report) return Error{report.error().kind, options.labels + ": " + report.error().message};
  const std::string md = markdownOf(*report, options.ct, options.labels);
  context.console.info(md);
  if (!options.markdown.empty())
    if (Status s = writeTextFile(md, options.markdown); !s) return s;
  if (!options.json.empty())
    if (Status s = writeTextFile(jsonOf(*report, options.ct, options.labels), options.json); !s) return s;
  return {};
}

}  // namespace

void addReportCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* command = cli.add_subcommand("report", "Table 1: direct isosurfacing of a CT versus its segmented bones");
  command->add_option("ct", options->ct, "the CT (DICOM folder or volume file)")->required();
  command->add_option("labels", options->labels, "its label volume (.seg.nrrd or .nii.gz)")->required();
  command->add_option("-o,--output", options->markdown, "write the report as Markdown here");
  command->add_option("--json", options->json, "write the report as JSON here");
  command->add_option("--truth", options->truth,
                      "truth labels on the same grid: each finished mesh's distance to the surface of the truth "
                      "label of the same name");
  addKeyOption(*command, context, "--iso", "report.direct_iso_hu", "HU of the direct isosurface");
  command->callback([&body, options] { body = [options](RunContext& c) { return runReport(c, *options); }; });
}

}  // namespace osteon::app
