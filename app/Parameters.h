#pragma once
// Every tunable parameter of the osteon executable, bound to its config key.

#include <filesystem>
#include <optional>

#include "config/ParameterRegistry.h"
#include "io/VolumeIO.h"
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
};

// The segmentation parameters with their choice keys parsed.
Expected<segmentation::SegmentationParams> segmentationParams(const OsteonParameters& params);

// Binds every field of `params` to its key ("io.max_voxels", "phantom.seed", …).
void registerParameters(config::ParameterRegistry& registry, OsteonParameters& params);

// The config file used when no --config is given: $OSTEON_CONFIG, then the
// config/ folder of the source tree the executable was built from.
std::optional<std::filesystem::path> defaultConfigPath();

}  // namespace osteon::app
