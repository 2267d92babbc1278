#include "Parameters.h"

#include <cstdlib>
#include <system_error>

namespace osteon::app {

namespace {

// The reading limits and the phantom's keys.
void registerInputs(config::ParameterRegistry& r, OsteonParameters& p) {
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
  r.add("phantom.cortex_thickness_scale", &ph.cortex_thickness_scale, 0.05, 2.0,
        "variant: the cortical shell's thickness times this (thin cortex)");
  r.add("phantom.cortex_hu_scale", &ph.cortex_hu_scale, 0.05, 2.0,
        "variant: the cortex's excess over muscle (50 HU) times this (dim cortex, low dose)");
  r.add("phantom.cortex_gap_fraction", &ph.cortex_gap_fraction, 0.0, 0.9,
        "variant: where 2 mm value noise is below this, the cortical shell is trabecular bone (broken cortex; 0.15 "
        "opens about 2 % of it in 1-2 mm patches)");
  r.add("phantom.contrast_vessel", &ph.contrast_vessel, "variant: a 350 HU popliteal artery against the femur's back");
  r.add("phantom.fracture", &ph.fracture,
        "a tibial plateau fracture: the anterolateral and medial plateau split off and displaced (one knee only)");
  r.add("phantom.fracture_gap_mm", &ph.fracture_gap_mm, 0.1, 5.0,
        "the bone a fracture line takes, mm; the fragments' displacement opens each line 1.5 mm more");
  r.add("phantom.legs", &ph.legs, 1, 2,
        "1: a right knee; 2: both knees side by side on one table (size and field of view in x are per leg)");
  r.add("phantom.femur_tibia_gap_mm", &ph.anatomy.femur_tibia_gap_mm, 0.5, 20.0,
        "narrowest joint space between femoral condyles and tibial plateau, mm");
  r.add("phantom.femur_patella_gap_mm", &ph.anatomy.femur_patella_gap_mm, 0.5, 20.0,
        "narrowest joint space behind the patella, mm");
  r.add("phantom.tibia_fibula_gap_mm", &ph.anatomy.tibia_fibula_gap_mm, 0.2, 20.0,
        "narrowest gap of the proximal tibiofibular joint, mm");
}

// The segmentation's method, smoothing and thresholds.
void registerSegmentationMethod(config::ParameterRegistry& r, OsteonParameters& p) {
  segmentation::SegmentationParams& sg = p.segmentation;
  r.add("segmentation.method", &p.method, {"watershed", "paper"},
        "seeds to bones: watershed (3D: the filled bone mask cut at its thin contacts, seeds competing where bones "
        "touch) or paper (slice by slice: growing, propagation, contour filling)");
  r.add("segmentation.structure_merge_ratio", &sg.structure_merge_ratio, 0.0, 1.0,
        "watershed method: two parts of the filled bone are one bone when the contact between them is at least this "
        "fraction as deep as the thinner part; 0 = every connected piece is one bone");
  r.add("segmentation.working_spacing_mm", &sg.working_spacing_mm, 0.0, 50.0,
        "watershed method: contacts are looked for on the CT interpolated onto voxels split into as many whole "
        "parts as stay at least this wide (a 4 mm voxel into two), mm; 0 = the CT's own grid");
  r.add("segmentation.smoothing.mode", &p.smoothing_mode, {"none", "slice", "volume"},
        "curvature-flow smoothing per slice (as in the paper), in 3D, or none");
  r.add("segmentation.smoothing.filter", &p.smoothing_filter, {"curvature_flow", "min_max_curvature_flow"},
        "ITK's curvature flow or its min-max variant");
  r.add("segmentation.smoothing.iterations", &sg.smoothing.iterations, 0, 100, "smoothing steps");
  r.add("segmentation.smoothing.time_step", &sg.smoothing.time_step, 0.0, 0.25,
        "time step per smoothing step, mm2 (ITK's physical units), capped at half the grid's stable step (0.125 "
        "h2 per slice, 0.0625 h2 in 3D, h the finest spacing); at most 0.25 per slice, 0.125 in 3D");
  r.add("segmentation.smoothing.min_max_radius", &sg.smoothing.min_max_radius, 1, 5,
        "stencil radius of the min-max variant, voxels");
  r.add("segmentation.bone_lower_hu", &sg.bone_hu.lower, -1024, 4000,
        "bone: smoothed HU from here (inclusive) up; also the contour level");
  r.add("segmentation.bone_upper_hu", &sg.bone_hu.upper, -1024, 32767, "bone: smoothed HU up to here, inclusive");
  r.add("segmentation.cortical_lower_hu", &sg.cortical_hu.lower, -1024, 4000,
        "automatic seeds: cortical bone from this HU (inclusive) up");
  r.add("segmentation.cortical_upper_hu", &sg.cortical_hu.upper, -1024, 32767,
        "automatic seeds: cortical bone up to this HU, inclusive");
}

// The segmentation's stages: seeds, propagation, filling, edges, touching bones, the flags, --auto.
void registerSegmentationStages(config::ParameterRegistry& r, OsteonParameters& p) {
  segmentation::SegmentationParams& sg = p.segmentation;
  r.add("segmentation.seed_min_area_mm2", &sg.seed_min_area_mm2, 0.0, 10000.0,
        "automatic seeds: drop those whose region in its slice is smaller, mm2");
  r.add("segmentation.propagation_window", &sg.propagation_window, 1, 15,
        "seed propagation looks at an n x n window in the next slice; odd, pixels");
  r.add("segmentation.fill_close_gaps_mm", &sg.fill_close_gaps_mm, 0.0, 30.0,
        "broken cortex: gaps up to twice this are closed before filling, and the holes so enclosed filled when "
        "their median HU is above halfway between soft tissue and bone, mm; 0 = off");
  r.add("segmentation.dim_edge_reach_mm", &sg.dim_edge_reach_mm, 0.0, 30.0,
        "dim cortex: a voxel below the bone threshold next to a bone joins it when brighter than halfway between "
        "soft tissue and the brightest voxel within this reach, mm; 0 = off");
  r.add("segmentation.edge_trim_depth_mm", &sg.edge_trim_depth_mm, 0.0, 10.0,
        "partial volume: a bone's outer voxels below their local half-maximum leave it up to this deep, mm; 0 = "
        "never");
  r.add("segmentation.small_bone_fraction", &sg.small_bone_fraction, 0.0, 1.0,
        "method watershed: warn of a bone left with under this fraction of the bone its seeds lie in (shared "
        "equally with the other bones seeded there); 0 = never");
  r.add("segmentation.split_thickness_weight", &sg.split_thickness_weight, 0.0, 4.0,
        "method watershed, bones that touch: a front's step costs (the bones' median thickness / the thickness "
        "there)^this more, so they meet where the bone between their seeds is thinnest; 0 = halfway between seeds");
  r.add("segmentation.split_valley_radius_mm", &sg.split_valley_radius_mm, 0.1, 20.0,
        "bones that touch: dark valleys (a joint space, a disc) up to twice this wide slow the competing fronts, mm");
  r.add("segmentation.split_barrier_factor", &sg.split_barrier_factor, 0.0, 1000.0,
        "bones that touch: a step into a valley as deep as the bones' median HU above the threshold costs this many "
        "times its length more; 0 = valleys do not count");
  r.add("segmentation.leak_area_ratio", &sg.check_limits.leak_area_ratio, 1.0, 100.0,
        "summary flag leak-suspected: a slice with this many times the bone's area in the slice before...");
  r.add("segmentation.leak_min_step_mm2", &sg.check_limits.leak_min_step_mm2, 0.0, 100000.0,
        "...and at least this much more area, mm2");
  r.add("segmentation.wide_contact_mm2", &sg.check_limits.wide_contact_mm2, 0.0, 1000000.0,
        "summary flag wide-contact: bones sharing more than this surface may be one bone cut in two, mm2");
  r.add("segmentation.scan_bone_reach_mm", &sg.scan_bone_reach_mm, 0.0, 200.0,
        "at the scan's own thresholds, bones grow only this near the scan's bright bone (cartilage and organs with "
        "contrast stay out), mm; 0 = anywhere");
  r.add("segmentation.contour_method", &p.contour_method, {"marching_squares", "edge_tracking"},
        "how closed contours are extracted");
  r.add("segmentation.auto_min_bone_volume_ml", &sg.auto_min_bone_volume_ml, 0.0, 10000.0,
        "automatic seeds: drop groups (bones) whose regions are smaller, mL");
  r.add("segmentation.auto_split_step_hu", &sg.auto_split_step_hu, 1, 1000,
        "automatic seeds, touching bones: steps in which the cortical threshold is raised, HU");
  r.add("segmentation.auto_split_max_hu", &sg.auto_split_max_hu, -1024, 4000,
        "automatic seeds, touching bones: highest threshold tried; at or below cortical_lower_hu = never split");
  r.add("segmentation.touching_core_depth_mm", &sg.touching_core_depth_mm, 0.0, 50.0,
        "touching bones: the parts of a group deeper than this are cores; with --auto a group with two or more is "
        "split at its thin contacts, with seeds a core holding one bone's seeds is that bone's from the start, mm; "
        "0 = never");
}

// Where the segmentation looks: the thresholds' mode, the body, seed placement, confidence.
void registerSegmentationSearch(config::ParameterRegistry& r, OsteonParameters& p) {
  segmentation::SegmentationParams& sg = p.segmentation;
  r.add("segmentation.thresholds", &p.threshold_mode, {"fixed", "scan", "auto"},
        "bone and cortical lower bounds: fixed (the values above), scan (estimated from the scan's histogram), "
        "or auto (fixed unless they find no bone at the seeds, or none with --auto)");
  r.add("segmentation.restrict_to_body", &sg.restrict_to_body,
        "look for bone only inside the patient's body (excludes the table)");
  r.add("segmentation.body_threshold_hu", &sg.body_threshold_hu, -1024, 1000,
        "the body: every sizeable area above this HU per slice, holes filled");
  r.add("segmentation.body_min_area_mm2", &sg.body_min_area_mm2, 0.0, 1e6,
        "an area above the body threshold smaller than this in its slice is not body, mm2");
  r.add("segmentation.body_min_thickness_mm", &sg.body_min_thickness_mm, 0.0, 500.0,
        "an area above the body threshold that holds no disc this wide is not body (the table's shell), mm");
  r.add("segmentation.seed_snap_mm", &sg.seed_snap_mm, 0.0, 50.0,
        "a seed off bone moves to the brightest bone voxel within this distance, mm");
  r.add("segmentation.seed_enclosure_mm", &sg.seed_enclosure_mm, 1.0, 500.0,
        "a seed inside a bone grows from the cortex that rays from it meet within this distance, mm");
  r.add("segmentation.confidence_delta_fraction", &sg.confidence.delta_fraction, 0.01, 0.5,
        "--confidence: the bone threshold moves down and up by this share of its height above soft tissue");
  r.add("segmentation.confidence_seed_moves", &sg.confidence.seed_moves, 0, 10,
        "--confidence: runs with every seed moved, the n-th by n x confidence_seed_move_mm; 0 = none");
  r.add("segmentation.confidence_seed_move_mm", &sg.confidence.seed_move_mm, 0.5, 100.0,
        "--confidence: how far the first seed move goes (to the nearest point of its bone that far and 2 mm "
        "inside), mm");
  r.add("segmentation.seed_rays", &sg.seed_rays, 4, 360, "a seed inside a bone: rays cast in its slice");
  r.add("segmentation.seed_rays_may_miss", &sg.seed_rays_may_miss, 0, 359,
        "a seed inside a bone: rays that may escape through gaps in a broken cortex; fewer than seed_rays");
}

// The meshes' and the report's keys.
void registerOutputs(config::ParameterRegistry& r, OsteonParameters& p) {
  mesh::BoneMeshParams& m = p.mesh;
  r.add("mesh.smoothing", &p.mesh_smoothing, {"taubin", "laplacian", "none"},
        "mesh smoothing: Taubin (keeps the volume), Laplacian (as in the paper, shrinks) or none");
  r.add("mesh.iterations", &m.smoothing.iterations, 0, 1000, "smoothing iterations (Taubin: lambda|mu pairs)");
  r.add("mesh.lambda", &m.smoothing.lambda, 0.0, 1.0, "smoothing step towards the neighbours' mean");
  r.add("mesh.mu", &m.smoothing.mu, -1.0, 0.0, "Taubin's inflating step; negative, |mu| > lambda");
  r.add("mesh.simplify_ratio", &m.simplification.target_ratio, 0.0, 1.0,
        "keep this fraction of the triangles; 1 = no simplification");
  r.add("mesh.simplify_error_mm", &m.simplification.max_error_mm, 0.0, 100.0,
        "simplification stops before a deviation larger than this, mm; 0 = no limit");
  r.add("mesh.contact_gap_voxels", &m.contact_gap_voxels, 0.0, 2.0,
        "meshes of touching bones keep this far apart (finest voxel spacings), so they never cross at rest; "
        "0 = each bone smoothed on its own");
  r.add("mesh.keep_voxel_volume", &m.keep_voxel_volume,
        "move each finished mesh out along its normals until it holds its voxels' volume");
  r.add("report.direct_iso_hu", &p.report_iso_hu, -1024.0, 4000.0,
        "HU at which the raw CT is isosurfaced directly, for the comparison in the report");
}

}  // namespace

void registerParameters(config::ParameterRegistry& r, OsteonParameters& p) {
  registerInputs(r, p);
  registerSegmentationMethod(r, p);
  registerSegmentationStages(r, p);
  registerSegmentationSearch(r, p);
  registerOutputs(r, p);
}

Expected<mesh::BoneMeshParams> meshParams(const OsteonParameters& params) {
  mesh::BoneMeshParams out = params.mesh;
  if (params.mesh_smoothing == "taubin")
    out.smoothing.method = mesh::SmoothingMethod::Taubin;
  else if (params.mesh_smoothing == "laplacian")
    out.smoothing.method = mesh::SmoothingMethod::Laplacian;
  else
    out.smoothing.method = mesh::SmoothingMethod::None;
  if (Status s = mesh::validate(out); !s) return s.error();
  return out;
}

Expected<segmentation::SegmentationParams> segmentationParams(const OsteonParameters& params) {
  segmentation::SegmentationParams out = params.segmentation;
  auto mode = segmentation::parseSmoothingMode(params.smoothing_mode);
  if (!mode) return mode.error();
  auto filter = segmentation::parseSmoothingFilter(params.smoothing_filter);
  if (!filter) return filter.error();
  auto contours = segmentation::parseContourMethod(params.contour_method);
  if (!contours) return contours.error();
  auto thresholds = segmentation::parseThresholdMode(params.threshold_mode);
  if (!thresholds) return thresholds.error();
  out.thresholds = *thresholds;
  auto method = segmentation::parseSegmentationMethod(params.method);
  if (!method) return method.error();
  out.method = *method;
  out.smoothing.mode = *mode;
  out.smoothing.filter = *filter;
  out.contour_method = *contours;
  if (Status s = segmentation::validate(out); !s) return s.error();
  return out;
}

std::string configFileText(const config::ParameterRegistry& registry) {
  return registry.yamlText(
      "# Osteon's parameters, written by `osteon --print-config` from the one place each key,\n"
      "# its range, default and meaning are written (app/Parameters.cpp); with no --config and\n"
      "# no $OSTEON_CONFIG this file is read. Every key can be overridden on the command line with\n"
      "# --set key=value (or a subcommand's own option); `osteon --list-keys` prints one per line.\n"
      "# After changing a key in app/Parameters.cpp: build/app/osteon --print-config > config/osteon.yaml\n");
}

std::optional<std::filesystem::path> defaultConfigPath() {
  std::error_code ec;
  if (const char* env = std::getenv("OSTEON_CONFIG"); env && *env) return std::filesystem::path(env);
  const std::filesystem::path built_in = std::filesystem::path(OSTEON_CONFIG_DIR) / "osteon.yaml";
  if (std::filesystem::exists(built_in, ec)) return built_in;
  return std::nullopt;
}

}  // namespace osteon::app
