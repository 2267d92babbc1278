#include "segmentation/SegmentationParams.h"

#include <ostream>

namespace osteon::segmentation {
namespace {

template <class Enum, size_t N>
Expected<Enum> parseChoice(const std::string& text, const std::pair<const char*, Enum> (&choices)[N],
                           const char* what) {
  for (const auto& [name, value] : choices)
    if (text == name) return value;
  std::string allowed;
  for (const auto& choice : choices) allowed += (allowed.empty() ? "" : ", ") + std::string(choice.first);
  return badInput(std::string(what) + ": unknown value '" + text + "' (allowed: " + allowed + ")");
}

constexpr std::pair<const char*, SmoothingMode> kModes[] = {
    {"none", SmoothingMode::None}, {"slice", SmoothingMode::PerSlice}, {"volume", SmoothingMode::Volume}};
constexpr std::pair<const char*, SmoothingFilter> kFilters[] = {
    {"curvature_flow", SmoothingFilter::CurvatureFlow},
    {"min_max_curvature_flow", SmoothingFilter::MinMaxCurvatureFlow}};
constexpr std::pair<const char*, ContourMethod> kContours[] = {{"marching_squares", ContourMethod::MarchingSquares},
                                                               {"edge_tracking", ContourMethod::EdgeTracking}};
constexpr std::pair<const char*, ThresholdMode> kThresholdModes[] = {
    {"fixed", ThresholdMode::Fixed}, {"scan", ThresholdMode::Scan}, {"auto", ThresholdMode::Automatic}};

constexpr std::pair<const char*, SegmentationMethod> kMethods[] = {{"watershed", SegmentationMethod::Watershed},
                                                                   {"paper", SegmentationMethod::Paper}};

template <class Enum, size_t N>
const char* nameOf(Enum value, const std::pair<const char*, Enum> (&choices)[N]) {
  for (const auto& [name, v] : choices)
    if (v == value) return name;
  return "?";
}

Status checkRange(const HuRange& range, const char* key) {
  if (range.lower > range.upper)
    return badInput(std::string("segmentation.") + key + "_lower_hu: " + std::to_string(range.lower) +
                    " is above the upper bound " + std::to_string(range.upper));
  return {};
}

}  // namespace

const char* toString(SmoothingMode mode) { return nameOf(mode, kModes); }
const char* toString(SmoothingFilter filter) { return nameOf(filter, kFilters); }
const char* toString(ContourMethod method) { return nameOf(method, kContours); }
const char* toString(ThresholdMode mode) { return nameOf(mode, kThresholdModes); }
const char* toString(SegmentationMethod method) { return nameOf(method, kMethods); }
Expected<SegmentationMethod> parseSegmentationMethod(const std::string& text) {
  return parseChoice(text, kMethods, "segmentation.method");
}
Expected<ThresholdMode> parseThresholdMode(const std::string& text) {
  return parseChoice(text, kThresholdModes, "segmentation.thresholds");
}
Expected<SmoothingMode> parseSmoothingMode(const std::string& text) {
  return parseChoice(text, kModes, "segmentation.smoothing.mode");
}
Expected<SmoothingFilter> parseSmoothingFilter(const std::string& text) {
  return parseChoice(text, kFilters, "segmentation.smoothing.filter");
}
Expected<ContourMethod> parseContourMethod(const std::string& text) {
  return parseChoice(text, kContours, "segmentation.contour_method");
}

std::ostream& operator<<(std::ostream& out, const SegmentationParams& p) {
  const SmoothingParams& s = p.smoothing;
  out << "method " << toString(p.method) << "; smoothing " << toString(s.mode);
  if (s.mode != SmoothingMode::None)
    out << " (" << toString(s.filter) << ", " << s.iterations << " iterations, time step " << s.time_step << ")";
  out << "; thresholds " << toString(p.thresholds) << ", bone " << p.bone_hu.lower << ".." << p.bone_hu.upper
      << " HU, cortical seeds " << p.cortical_hu.lower << ".." << p.cortical_hu.upper
      << " HU, seed regions >= " << p.seed_min_area_mm2 << " mm2; propagation window " << p.propagation_window << "x"
      << p.propagation_window << "; dim edges within " << p.dim_edge_reach_mm << " mm; at the scan's thresholds within "
      << p.scan_bone_reach_mm << " mm of bright bone; contours " << toString(p.contour_method)
      << "; auto bones >= " << p.auto_min_bone_volume_ml << " mL, split up to " << p.auto_split_max_hu
      << " HU in steps of " << p.auto_split_step_hu << " or at contacts thinner than " << 2 * p.touching_core_depth_mm
      << " mm; structures merged across contacts >= " << p.structure_merge_ratio
      << " of their depth, on voxels of at least " << p.working_spacing_mm << " mm";
  if (p.restrict_to_body)
    out << "; body above " << p.body_threshold_hu << " HU, areas >= " << p.body_min_area_mm2 << " mm2 and "
        << p.body_min_thickness_mm << " mm thick";
  return out;
}

Status validate(const SegmentationParams& p) {
  const SmoothingParams& s = p.smoothing;
  if (s.iterations < 0) return badInput("segmentation.smoothing.iterations: must not be negative");
  const double stable = s.mode == SmoothingMode::Volume ? 0.125 : 0.25;
  if (s.mode != SmoothingMode::None && (s.time_step <= 0 || s.time_step > stable))
    return badInput("segmentation.smoothing.time_step: " + std::to_string(s.time_step) + " is outside (0, " +
                    std::to_string(stable) + "], where curvature flow is stable for mode " + toString(s.mode));
  if (Status st = checkRange(p.bone_hu, "bone"); !st) return st;
  if (Status st = checkRange(p.cortical_hu, "cortical"); !st) return st;
  if (p.propagation_window < 1 || p.propagation_window % 2 == 0)
    return badInput("segmentation.propagation_window: must be an odd number of pixels, got " +
                    std::to_string(p.propagation_window));
  if (p.structure_merge_ratio < 0 || p.structure_merge_ratio > 1)
    return badInput("segmentation.structure_merge_ratio: must lie in [0, 1], got " +
                    std::to_string(p.structure_merge_ratio));
  if (p.edge_trim_depth_mm < 0) return badInput("segmentation.edge_trim_depth_mm: must not be negative");
  if (p.seed_rays < 1 || p.seed_rays_may_miss < 0 || p.seed_rays_may_miss >= p.seed_rays)
    return badInput("segmentation.seed_rays_may_miss: must lie in [0, seed_rays), got " +
                    std::to_string(p.seed_rays_may_miss) + " of " + std::to_string(p.seed_rays));
  if (p.split_valley_radius_mm <= 0) return badInput("segmentation.split_valley_radius_mm: must be positive");
  if (p.split_barrier_factor < 0) return badInput("segmentation.split_barrier_factor: must not be negative");
  if (p.split_thickness_weight < 0) return badInput("segmentation.split_thickness_weight: must not be negative");
  if (p.small_bone_fraction < 0 || p.small_bone_fraction > 1)
    return badInput("segmentation.small_bone_fraction: must lie in [0, 1]");
  if (p.working_spacing_mm < 0) return badInput("segmentation.working_spacing_mm: must not be negative");
  if (p.confidence.delta_fraction <= 0 || p.confidence.seed_moves < 0 || p.confidence.seed_move_mm <= 0)
    return badInput(
        "segmentation.confidence_*: the threshold's share and the seed move must be positive, the "
        "seed moves 0 or more");
  if (p.auto_split_step_hu < 1) return badInput("segmentation.auto_split_step_hu: must be at least 1");
  if (p.cortical_hu.lower < p.bone_hu.lower)
    return badInput(
        "segmentation.cortical_lower_hu: must not be below segmentation.bone_lower_hu (cortical seeds "
        "have to lie on bone)");
  return {};
}

}  // namespace osteon::segmentation
