#pragma once
// A bicondylar tibial plateau fracture (Schatzker V) for the reduction lesson: a
// wedge of the lateral condyle (in front of the fibula's facet) and the medial
// condyle split off the tibia by oblique fracture lines, each fragment displaced as
// the injury left it (opened away from the rest, slid down along the fracture,
// tilted a degree or two). Shapes in the knee's LPS mm, as KneeAnatomy's.

#include <array>

#include "common/Pose.h"
#include "phantom/KneeAnatomy.h"

namespace osteon::phantom {

class PlateauFracture {
 public:
  static constexpr int kFragmentCount = 2;

  // `gap_mm`: the bone the fracture line itself takes (its width before the
  // displacement opens it further). Not `displaced`: the fragments stay where they
  // broke off (a reduction lesson meshes them there and starts from injury()).
  PlateauFracture(const KneeAnatomy& anatomy, double gap_mm, bool displaced = true);

  static const char* fragmentName(int fragment);  // "tibia-lateral-fragment", "tibia-medial-fragment"
  static Rgb fragmentColor(int fragment);

  // Signed distance to what stays of the tibia (the shaft and the plateau's middle).
  double remainingTibiaSdf(const Vec3& p) const;
  // Signed distance to the fragment as displaced (exact within 8 mm of its part of
  // the plateau, a lower bound farther out), and the intact point `p` came from
  // (where the fragment's tissue is as in the intact tibia).
  double fragmentSdf(int fragment, const Vec3& p, Vec3* intact = nullptr) const;
  // Where the injury moved the fragment: displaced = displacement.apply(intact).
  const Pose& displacement(int fragment) const { return displacement_[static_cast<size_t>(fragment)]; }
  // The pose that puts the displaced fragment back: its truth reduction.
  Pose reduction(int fragment) const;
  // Where the injury moves the fragment as rasterized: the displacement when the
  // fragments stay in place, else none.
  Pose injury(int fragment) const;

 private:
  // Signed distance to the fragment's part of space in the intact tibia (beyond
  // its fracture planes).
  double regionSdf(int fragment, const Vec3& intact) const;

  const KneeAnatomy& anatomy_;
  double gap_mm_;
  double plateau_top_z_;
  std::array<Pose, kFragmentCount> displacement_, injury_;
};

}  // namespace osteon::phantom
