#pragma once
// Keeps the meshes of labels that touch from crossing at rest. The labels share
// a boundary (every voxel belongs to one bone), and each bone's mesh is smoothed
// on its own, so two smoothed surfaces crossed there: the default phantom's tibia
// and fibula showed 27 crossing triangle pairs before anyone moved a bone. Here a
// bone's vertices are held on its own side of that boundary (the Voronoi boundary
// between its voxel centres and the other labels'), a gap away from it.

#include <cstdint>
#include <vector>

#include "common/TriangleMesh.h"
#include "common/Volume.h"
#include "mesh/MarchingCubes.h"

namespace osteon::mesh {

class OwnSideField {
 public:
  // Label `value`'s side over its box (labelBoxes()) plus `margin_voxels`, from
  // two distance transforms of that crop. Other labels farther than the margin
  // do not count.
  OwnSideField(const LabelImage& labels, uint8_t value, const LabelBox& box, int margin_voxels = 4);

  // Whether another label comes within the margin at all (else nothing to keep).
  bool touchesOthers() const { return touches_others_; }
  // mm: the distance to the nearest voxel centre of another label minus the
  // distance to the nearest of this one, trilinear: > 0 on this label's side;
  // beyond the crop, the margin (free).
  double at(const Vec3& lps) const;
  Vec3 gradient(const Vec3& lps) const;  // by central differences, per mm
  // No other label within the margin of lps (at() is the margin there).
  bool farFromOthers(const Vec3& lps) const { return at(lps) >= 0.999999 * cap_mm_; }
  const Vec3& spacingMm() const { return crop_.spacing_mm; }

 private:
  VolumeGeometry crop_;
  std::vector<float> side_;
  float cap_mm_ = 0;
  bool touches_others_ = false;
};

// Moves each vertex whose side value is below gap_mm (too near the boundary, or
// across it) along the field's gradient until the value is gap_mm (a few Newton
// steps). The value grows by about 2 per mm away from the boundary, so each mesh
// keeps gap_mm / 2 from it and two touching bones' meshes end gap_mm apart at their
// vertices; then every triangle near the boundary, sampled half a voxel apart,
// is moved (its three corners alike) until no sample is nearer than half that.
// Returns how many vertices moved. Topology is unchanged.
size_t keepOnOwnSide(TriangleMesh& mesh, const OwnSideField& field, double gap_mm);

}  // namespace osteon::mesh
