#pragma once
// Every parameter of CT → labelled bones, with units, defaults and inclusivity.

#include <iosfwd>
#include <string>

#include "common/Expected.h"
#include "segmentation/BoneChecks.h"

namespace osteon::segmentation {

enum class SmoothingMode { None, PerSlice, Volume };
enum class SmoothingFilter { CurvatureFlow, MinMaxCurvatureFlow };
enum class ContourMethod { MarchingSquares, EdgeTracking };
// Fixed: bone_hu and cortical_hu as given. Scan: their lower bounds from the
// scan (ScanThresholds.h). Automatic: fixed, unless they find no bone (no seed of
// a bone in or on bone, or --auto finding nothing); then the scan's.
enum class ThresholdMode { Fixed, Scan, Automatic };
// Seeds to bones: Watershed, the 3D method (the filled bone mask cut at thin
// contacts, BoneStructures.h), or the paper's slice-by-slice growing,
// propagation and contour filling (the default until the 3D method holds the
// phantom's figures; docs/segmentation.md: the 3D method).
enum class SegmentationMethod { Watershed, Paper };

// An inclusive HU interval: lower <= value <= upper.
struct HuRange {
  int lower = 0;
  int upper = 0;
  bool contains(int hu) const { return hu >= lower && hu <= upper; }
};

struct SmoothingParams {
  SmoothingMode mode = SmoothingMode::PerSlice;  // per slice as in the paper, or in 3D
  SmoothingFilter filter = SmoothingFilter::CurvatureFlow;
  int iterations = 3;      // curvature-flow steps; 0 = no smoothing
  double time_step = 0.1;  // per step, mm² (ITK's units), capped at half the grid's stability limit
  int min_max_radius = 1;  // stencil radius of the min-max variant, voxels
};

// How far `osteon segment --confidence` moves the thresholds and the seeds
// (BoundaryConfidence.h).
struct ConfidenceOptions {
  // The bone threshold moves down and up by this share of its height above the
  // scan's soft tissue (at least 1 HU).
  double delta_fraction = 0.1;
  // Runs with every seed moved, the n-th by n × seed_move_mm (mm); 0 runs: none.
  int seed_moves = 2;
  double seed_move_mm = 5.0;
};

struct SegmentationParams {
  SegmentationMethod method = SegmentationMethod::Paper;
  SmoothingParams smoothing;
  // Region growing and the bone outline: smoothed voxels within this range,
  // inclusive, are bone. The lower bound is also the contour level.
  HuRange bone_hu{500, 3071};
  // Automatic seed search: voxels within this range, inclusive, are cortical
  // bone and can start a seed; their regions are grown within it too.
  HuRange cortical_hu{700, 3071};
  // Automatic seeds whose region covers less than this in its slice are dropped, mm².
  double seed_min_area_mm2 = 6.0;
  // Propagation looks at an n×n window of the next slice around every pixel of a
  // region for new seeds; odd, in pixels.
  int propagation_window = 3;
  ContourMethod contour_method = ContourMethod::MarchingSquares;
  // Broken cortex: before filling, each bone's pixels in a slice are closed over
  // ±this (gaps up to twice as wide), and a hole only that encloses is filled when
  // its median HU is above halfway between soft tissue and the scan's own bone
  // threshold; so are creases and what the bone encloses across the other two
  // axes (ContourFilling.h), mm; 0 = off.
  double fill_close_gaps_mm = 3.0;
  // Dim cortex: a voxel below bone_hu touching a bone joins it when brighter than
  // halfway between soft tissue and the brightest voxel within ±this, and at or
  // above the scan's own bone level (DimBoneEdges.h), mm; 0 = off.
  double dim_edge_reach_mm = 3.0;
  // The partial-volume layer: where the threshold lies below a bone edge's local
  // half-maximum, the outer voxels under it leave the bone up to this deep
  // (DimBoneEdges.h), mm; 0 = never.
  double edge_trim_depth_mm = 1.0;
  // The 3D method warns of a bone left with under this fraction of the bone its
  // seeds lie in (shared equally with the other bones seeded there); 0 = never.
  double small_bone_fraction = 0.2;
  // The 3D method, bones that touch: a front's step costs (the bones' median
  // thickness / the thickness there)^this more, so bones meet where the bone
  // between their seeds is thinnest (TouchingBones.h); 0 = halfway between seeds.
  double split_thickness_weight = 1.0;
  // Bones that touch: dark valleys up to twice this wide slow the fronts, mm, by
  // 1 + this factor × their depth over the bones' median HU above the threshold
  // (TouchingBones.h).
  double split_valley_radius_mm = 1.5;
  double split_barrier_factor = 20.0;
  // The summary's flags' limits (BoneChecks.h).
  CheckLimits check_limits;
  ConfidenceOptions confidence;
  // At the scan's own thresholds bones grow only within this distance of a voxel
  // at the scan's bright-bone level (NearBrightBone.h), mm; 0 = anywhere.
  double scan_bone_reach_mm = 15.0;
  // --auto: groups of seeds whose regions are smaller than this are dropped, mL.
  double auto_min_bone_volume_ml = 1.0;
  // --auto, bones that touch: a group is also looked at with its cortical range's
  // lower bound raised in steps of auto_split_step_hu up to auto_split_max_hu; at
  // the first level where it falls apart into two or more pieces of at least
  // auto_min_bone_volume_ml, each piece becomes a bone of its own. Lower than the
  // cortical lower bound = never split.
  int auto_split_step_hu = 100;
  int auto_split_max_hu = 1000;
  // Bones that touch through a thin contact: the parts of a group's filled shape
  // deeper than this inside it are cores (ThinContacts.h), mm; 0 = none. With
  // --auto, a group with two or more cores of auto_min_bone_volume_ml is split at
  // the contacts; with seeds, a core that holds the seeds of one bone only is
  // that bone's from the start of the split (TouchingBones.h).
  double touching_core_depth_mm = 2.5;
  // The 3D method: neighbouring basins of the filled mask's distance map are one
  // bone when their contact is at least this fraction as deep as the shallower
  // basin (BoneStructures.h); 0 = every connected piece of bone is one bone.
  double structure_merge_ratio = 0.6;
  // The 3D method looks for contacts on a grid of at most this spacing, the CT
  // interpolated onto it (WorkingGrid.h), mm; 0 = the CT's own grid.
  double working_spacing_mm = 2.0;
  ThresholdMode thresholds = ThresholdMode::Automatic;
  // Only voxels inside the patient's body can be bone: the body is, per slice,
  // every connected area above body_threshold_hu of at least body_min_area_mm2
  // that holds a disc body_min_thickness_mm wide, with its holes filled.
  bool restrict_to_body = true;
  int body_threshold_hu = -300;
  double body_min_area_mm2 = 300;
  double body_min_thickness_mm = 10;
  // A seed off bone snaps to the brightest in-range voxel within this distance, mm.
  double seed_snap_mm = 2.0;
  // A seed inside a bone is grown from the cortex that rays from it meet within
  // this distance, mm (SeedPlacement.h).
  double seed_enclosure_mm = 40.0;
  // ...cast as this many rays in the seed's slice, of which this many may escape
  // through gaps in a broken cortex.
  int seed_rays = 16;
  int seed_rays_may_miss = 3;
};

std::ostream& operator<<(std::ostream& out, const SegmentationParams& params);

// Errors name the parameter at fault ("segmentation.bone_lower_hu: …").
Status validate(const SegmentationParams& params);

const char* toString(SmoothingMode mode);
const char* toString(SmoothingFilter filter);
const char* toString(ContourMethod method);
const char* toString(ThresholdMode mode);
const char* toString(SegmentationMethod method);
Expected<SmoothingMode> parseSmoothingMode(const std::string& text);
Expected<SmoothingFilter> parseSmoothingFilter(const std::string& text);
Expected<ContourMethod> parseContourMethod(const std::string& text);
Expected<ThresholdMode> parseThresholdMode(const std::string& text);
Expected<SegmentationMethod> parseSegmentationMethod(const std::string& text);

}  // namespace osteon::segmentation
