// osteon mesh: a label volume to one closed, smoothed (and simplified) mesh per
// bone, plus one file holding them all.

#include <cstdio>

#include "Command.h"
#include "VolumeLoading.h"
#include "common/AtomicFile.h"
#include "mesh/MeshExport.h"
#include "mesh/MeshMetrics.h"
#include "osgkit/BoneGraph.h"

namespace osteon::app {
namespace {

struct MeshOptions {
  std::string input;
  std::string output_dir;
  std::string format = "stl";
  std::string labels;  // comma separated
};

Status writeOne(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path, const std::string& format) {
  if (format == "osgb" || format == "osgt") return osgkit::writeOsgFile(meshes, path);
  return mesh::writeMeshes(meshes, path);
}

Status runMesh(RunContext& context, const MeshOptions& options) {
  Console& c = context.console;
  auto params = meshParams(context.params);
  if (!params) return params.error();
  std::stringstream names(options.labels);
  for (std::string name; std::getline(names, name, ',');)
    if (!name.empty()) params->labels.push_back(name);
  const std::filesystem::path dir(options.output_dir);
  const std::filesystem::path all_bones = dir / ("bones." + options.format);
  if (Status st = prepareOutputFolder(all_bones); !st) return st;  // before any long work
  Stopwatch clock;
  auto labels = loadLabels(context, options.input);
  if (!labels) return labels.error();
  auto bones = mesh::meshBones(*labels, *params);
  if (!bones) return bones.error();
  const double mesh_seconds = clock.seconds();
  c.info("bones (marching cubes → " + std::string(mesh::toString(params->smoothing.method)) + " smoothing" +
         (params->simplification.target_ratio < 1 ? ", simplified" : "") + "):");
  for (size_t n = 0; n < bones->meshes.size(); ++n) {
    const TriangleMesh& m = bones->meshes[n];
    const mesh::BoneMeshStats& s = bones->stats[n];
    const mesh::MeshMetrics metrics = mesh::measure(m);
    char line[300];
    std::snprintf(line, sizeof line,
                  "  %-12s %8zu → %8lld triangles, %s, volume %.2f mL (voxels %.2f, before smoothing %.2f: "
                  "smoothing changed it %+.2f %%)",
                  m.name.c_str(), s.marching_cubes_triangles, static_cast<long long>(metrics.triangles),
                  metrics.watertight() ? "watertight" : "NOT watertight", metrics.volume_ml, s.voxel_volume_ml,
                  s.volume_before_smoothing_ml,
                  100.0 * (s.volume_after_smoothing_ml / s.volume_before_smoothing_ml - 1.0));
    c.info(line);
    const std::filesystem::path path = dir / (m.name + "." + options.format);
    if (Status st = writeOne({m}, path, options.format); !st) return st;
  }
  if (Status st = writeOne(bones->meshes, all_bones, options.format); !st) return st;
  c.info("meshed in " + formatSeconds(mesh_seconds) + "; wrote " + std::to_string(bones->meshes.size()) +
         " bone files and " + describeWrittenFile(all_bones));
  return {};
}

}  // namespace

void addMeshCommand(CLI::App& cli, RunContext& context, CommandBody& body) {
  auto options = std::make_shared<MeshOptions>();
  CLI::App* command = cli.add_subcommand("mesh", "Mesh each bone of a label volume: closed, smoothed, simplified");
  command->add_option("input", options->input, "label volume (.seg.nrrd or .nii.gz)")->required();
  command->add_option("-o,--output", options->output_dir, "output folder: one file per bone, and bones.<format>")
      ->required();
  std::vector<std::string> formats;
  std::string format_help;
  for (const mesh::MeshFileFormat& f : mesh::meshFileFormats()) {
    formats.push_back(f.name);
    format_help += std::string("\n  ") + f.name + ": " + f.description;
  }
  formats.insert(formats.end(), {"osgb", "osgt"});
  format_help += "\n  osgb, osgt: OpenSceneGraph's binary and text scene files, with colours and names";
  command->add_option("--format", options->format, "the files' format:" + format_help)
      ->check(CLI::IsMember(formats))
      ->capture_default_str();
  command->add_option("--labels", options->labels, "only these bones, comma separated");
  addKeyOption(*command, context, "--smooth", "mesh.smoothing", "taubin, laplacian or none");
  addKeyOption(*command, context, "--iterations", "mesh.iterations", "smoothing iterations");
  addKeyOption(*command, context, "--simplify", "mesh.simplify_ratio", "keep this fraction of the triangles");
  command->callback([&body, options] { body = [options](RunContext& c) { return runMesh(c, *options); }; });
}

}  // namespace osteon::app
