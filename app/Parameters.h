#pragma once
// Every tunable parameter of the osteon executable, bound to its config key.

#include <filesystem>
#include <optional>

#include "config/ParameterRegistry.h"
#include "io/VolumeIO.h"
#include "phantom/KneePhantom.h"

namespace osteon::app {

struct OsteonParameters {
  io::ReadOptions read;
  phantom::PhantomParams phantom;
};

// Binds every field of `params` to its key ("io.max_voxels", "phantom.seed", …).
void registerParameters(config::ParameterRegistry& registry, OsteonParameters& params);

// The config file used when no --config is given: $OSTEON_CONFIG, then the
// config/ folder of the source tree the executable was built from.
std::optional<std::filesystem::path> defaultConfigPath();

}  // namespace osteon::app
