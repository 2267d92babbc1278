#include "Parameters.h"

#include <cstdlib>
#include <system_error>

namespace osteon::app {

void registerParameters(config::ParameterRegistry& r, OsteonParameters& p) {
  r.add("io.max_voxels", &p.read.max_voxels, 1, int64_t{1} << 40,
        "refuse volumes whose header claims more voxels than this, before allocating");
  r.add("io.slice_gap_tolerance", &p.read.slice_gap_tolerance, 0.0, 1.0,
        "largest deviation of a DICOM slice gap from the median gap, as a fraction of it");

  phantom::PhantomParams& ph = p.phantom;
  r.add("phantom.size", &ph.size, 8, 4096, "voxels along x, y, z");
  r.add("phantom.field_of_view_mm", &ph.field_of_view_mm, 1.0, 2000.0,
        "extent covered along x, y, z when spacing_mm is 0, mm");
  r.add("phantom.spacing_mm", &ph.spacing_mm, 0.0, 100.0, "voxel spacing along x, y, z, mm; 0 = field of view / size");
  r.add("phantom.seed", &ph.seed, 0, UINT64_MAX, "random seed; the same seed gives the same phantom");
  r.add("phantom.noise_sigma_hu", &ph.noise_sigma_hu, 0.0, 500.0, "sigma of the Gaussian image noise, HU");
  r.add("phantom.blur_sigma_mm", &ph.blur_sigma_mm, 0.0, 10.0, "sigma of the partial-volume blur, mm");
  r.add("phantom.seeds_per_bone", &ph.seeds_per_bone, 1, 100, "seeds written per bone");
  r.add("phantom.speck_count", &ph.speck_count, 0, 100, "bright noise specks placed in the muscle");
  r.add("phantom.femur_tibia_gap_mm", &ph.anatomy.femur_tibia_gap_mm, 0.5, 20.0,
        "narrowest joint space between femoral condyles and tibial plateau, mm");
  r.add("phantom.femur_patella_gap_mm", &ph.anatomy.femur_patella_gap_mm, 0.5, 20.0,
        "narrowest joint space behind the patella, mm");
  r.add("phantom.tibia_fibula_gap_mm", &ph.anatomy.tibia_fibula_gap_mm, 0.2, 20.0,
        "narrowest gap of the proximal tibiofibular joint, mm");
}

std::optional<std::filesystem::path> defaultConfigPath() {
  std::error_code ec;
  if (const char* env = std::getenv("OSTEON_CONFIG"); env && *env) return std::filesystem::path(env);
  const std::filesystem::path built_in = std::filesystem::path(OSTEON_CONFIG_DIR) / "osteon.yaml";
  if (std::filesystem::exists(built_in, ec)) return built_in;
  return std::nullopt;
}

}  // namespace osteon::app
