#include "phantom/PlateauFracture.h"

#include <algorithm>
#include <cmath>

namespace osteon::phantom {
namespace {

constexpr int kLateral = 0, kMedial = 1;
constexpr double kExactWithinMm = 8;  // beyond the joint spaces' reach (the rasterizer's 5.5 mm)

// Signed distance to the half-space n · (p − on) ≤ 0 (n need not be unit).
double halfSpace(const Vec3& p, const Vec3& on, const Vec3& n) { return dot(p - on, normalized(n)); }

// A tilt of `degrees` about the axis through `hinge`, then a shift.
Pose hingeTilt(const Vec3& hinge, const Vec3& axis, double degrees, const Vec3& shift_mm) {
  Pose pose;
  pose.rotation = axisAngleRotation(axis, degrees * M_PI / 180);
  pose.translation_mm = hinge - pose.rotation * hinge + shift_mm;
  return pose;
}

}  // namespace

PlateauFracture::PlateauFracture(const KneeAnatomy& anatomy, double gap_mm, bool displaced)
    : anatomy_(anatomy), gap_mm_(gap_mm), plateau_top_z_(anatomy.plateauTopZ()) {
  const double top = plateau_top_z_;
  // Each fragment is moved away from every fracture face it has (opened 1.5 mm along
  // each face's normal) and slid 2.5 mm down along them, so it cannot enter what stays
  // of the tibia; its small tilt closes no face by more than the opening.
  // Lateral: faces x = −10 + 0.25 (z − top) and y = 12; tilted 1° about their edge
  // (which closes one face by up to 0.6 mm where it is widest).
  const Vec3 lateral_n = normalized(Vec3{1, 0, -0.25}), edge = normalized(Vec3{0.25, 0, 1});
  displacement_[kLateral] = hingeTilt({-10, 12, top}, edge, 1, -1.5 * lateral_n + Vec3{0, -1.5, 0} + -2.5 * edge);
  // Medial: the face x = 14 − 0.2 (z − top); its rim tilted 1.5° down about the line's
  // top (which closes the line by up to 1 mm at its deep end).
  const Vec3 medial_n = normalized(Vec3{-1, 0, -0.2}), down_medial = normalized(Vec3{0.2, 0, -1});
  displacement_[kMedial] = hingeTilt({14, 6, top}, {0, 1, 0}, 1.5, -1.5 * medial_n + 2.5 * down_medial);
  if (!displaced) std::swap(displacement_, injury_);
}

Pose PlateauFracture::injury(int fragment) const { return injury_[static_cast<size_t>(fragment)]; }

const char* PlateauFracture::fragmentName(int fragment) {
  return fragment == kLateral ? "tibia-lateral-fragment" : "tibia-medial-fragment";
}

Rgb PlateauFracture::fragmentColor(int fragment) {
  return fragment == kLateral ? Rgb{0.863, 0.737, 0.353} : Rgb{0.651, 0.478, 0.765};
}

double PlateauFracture::regionSdf(int fragment, const Vec3& q) const {
  const double top = plateau_top_z_;
  if (fragment == kLateral) {
    // A wedge of the lateral condyle: lateral of an oblique line that leans outwards
    // with depth (it leaves the tibia through the lateral metaphysis), in front of
    // y = 12 (the fibula's facet behind it stays on the tibia).
    const double split = halfSpace(q, {-10, 0, top}, {1, 0, -0.25});
    const double back = halfSpace(q, {0, 12, 0}, {0, 1, 0});
    return std::max(split, back);
  }
  // The medial condyle, medial of a line that leans inwards with depth.
  return halfSpace(q, {14, 0, top}, {-1, 0, -0.2});
}

double PlateauFracture::remainingTibiaSdf(const Vec3& p) const {
  double d = anatomy_.boneSdf(Bone::Tibia, p);
  for (int f = 0; f < kFragmentCount; ++f) d = std::max(d, 0.5 * gap_mm_ - regionSdf(f, p));
  return d;
}

double PlateauFracture::fragmentSdf(int fragment, const Vec3& p, Vec3* intact) const {
  const Pose& moved = displacement_[static_cast<size_t>(fragment)];
  const Vec3 q = transposed(moved.rotation) * (p - moved.translation_mm);
  if (intact) *intact = q;
  const double region = regionSdf(fragment, q) + 0.5 * gap_mm_;
  if (region > kExactWithinMm) return region;  // far from the fragment: a lower bound is enough
  return std::max(anatomy_.boneSdf(Bone::Tibia, q), region);
}

Pose PlateauFracture::reduction(int fragment) const {
  const Pose& moved = displacement_[static_cast<size_t>(fragment)];
  const Mat3 back = transposed(moved.rotation);
  return {back, -1.0 * (back * moved.translation_mm)};
}

}  // namespace osteon::phantom
