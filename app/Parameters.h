#pragma once
// Every tunable parameter of the osteon executable, bound to its config key.

#include <filesystem>
#include <optional>

#include "config/ParameterRegistry.h"
#include "io/VolumeIO.h"
#include "mesh/BoneMeshing.h"
#include "phantom/KneePhantom.h"
#include "segmentation/SegmentationParams.h"

namespace osteon::app {

struct OsteonParameters {
  io::ReadOptions read;
  phantom::PhantomParams phantom;
  segmentation::SegmentationParams segmentation;  // its enums are set from the texts below
  std::string smoothing_mode = "slice";
  std::string smoothing_filter = "curvature_flow";
  std::string contour_method = "marching_squares";
  std::string threshold_mode = "auto";
  std::string method = "paper";
  mesh::BoneMeshParams mesh;  // its smoothing method is set from the text below
  std::string mesh_smoothing = "taubin";
  double report_iso_hu = 500;  // direct isosurfacing of the raw CT, for the report
};

// The meshing parameters with the smoothing method parsed.
Expected<mesh::BoneMeshParams> meshParams(const OsteonParameters& params);

// The segmentation parameters with their choice keys parsed.
Expected<segmentation::SegmentationParams> segmentationParams(const OsteonParameters& params);

// Binds every field of `params` to its key ("io.max_voxels", "phantom.seed", …).
void registerParameters(config::ParameterRegistry& registry, OsteonParameters& params);

// A config file of every key with its current value under its help
// (`osteon --print-config`); config/osteon.yaml is this for the defaults.
std::string configFileText(const config::ParameterRegistry& registry);

// The config file used when no --config is given: $OSTEON_CONFIG, then the
// config/ folder of the source tree the executable was built from.
std::optional<std::filesystem::path> defaultConfigPath();

}  // namespace osteon::app
