#include "phantom/KneeAnatomy.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "phantom/Sdf.h"

namespace osteon::phantom {
namespace {

// Femur: a shaft widening through the metaphysis into two condyles.
constexpr Vec3 kShaftAxis{0, 2, 0};
constexpr double kFemurShaftRadius = 13.0;
constexpr Vec3 kFlareCentre{0, 5, 22};
constexpr Vec3 kFlareRadii{30, 20, 20};
constexpr Vec3 kMedialCondyle{20, 8, 12};
constexpr Vec3 kLateralCondyle{-20, 8, 12};
constexpr Vec3 kCondyleRadii{16, 22, 18};

// Tibia: a plateau over a shaft, with the tibial tuberosity in front.
constexpr double kPlateauThickness = 18.0;
constexpr double kTibiaShaftRadius = 14.0;
constexpr Vec3 kTibiaShaftAxis{0, 8, 0};

constexpr Vec3 kFibulaHeadRadii{9, 9, 11};
constexpr double kFibulaShaftRadius = 6.0;
constexpr Vec3 kPatellaRadii{21, 9, 19};

constexpr double kFar = 1e3;  // beyond the field of view: the shafts run out of the volume

// Points on an ellipsoid's surface, for measuring gaps to another bone.
std::vector<Vec3> ellipsoidSurface(const Vec3& centre, const Vec3& radii) {
  std::vector<Vec3> points;
  for (int a = 0; a <= 24; ++a) {
    const double theta = M_PI * a / 24;
    for (int b = 0; b < 48; ++b) {
      const double phi = 2 * M_PI * b / 48;
      points.push_back({centre[0] + radii[0] * std::sin(theta) * std::cos(phi),
                        centre[1] + radii[1] * std::sin(theta) * std::sin(phi),
                        centre[2] + radii[2] * std::cos(theta)});
    }
  }
  return points;
}

// Finds t in [0, t_max] where gap(t), increasing in t, equals `target` (bisection).
double solveGap(const std::function<double(double)>& gap, double target, double t_max) {
  double lo = 0, hi = t_max;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

KneeAnatomy::KneeAnatomy(const AnatomyParams& params) {
  placeBones(params);
  computeBounds();
}

const char* KneeAnatomy::boneName(Bone bone) {
  static constexpr const char* kNames[] = {"femur", "tibia", "fibula", "patella"};
  return kNames[static_cast<int>(bone)];
}

Rgb KneeAnatomy::boneColor(Bone bone) {
  static constexpr Rgb kColors[] = {
      {0.945, 0.839, 0.569},  // femur: bone ivory
      {0.502, 0.682, 0.502},  // tibia: green
      {0.847, 0.396, 0.310},  // fibula: red
      {0.435, 0.722, 0.824},  // patella: blue
  };
  return kColors[static_cast<int>(bone)];
}

double KneeAnatomy::femurSdf(const Vec3& p) const {
  const double shaft =
      sdf::capsule(p, {kShaftAxis[0], kShaftAxis[1], 20}, {kShaftAxis[0], kShaftAxis[1], kFar}, kFemurShaftRadius);
  const double flare = sdf::ellipsoid(p, kFlareCentre, kFlareRadii);
  const double condyles = sdf::smoothUnion(sdf::ellipsoid(p, kMedialCondyle, kCondyleRadii),
                                           sdf::ellipsoid(p, kLateralCondyle, kCondyleRadii), 4.0);
  return sdf::smoothUnion(sdf::smoothUnion(shaft, flare, 8.0), condyles, 8.0);
}

double KneeAnatomy::tibiaSdf(const Vec3& p) const {
  const double plateau =
      sdf::roundedEllipticCylinder(p, 0, 6, 40, 27, plateau_top_z_ - kPlateauThickness, plateau_top_z_, 3.0);
  const double shaft = sdf::capsule(p, {kTibiaShaftAxis[0], kTibiaShaftAxis[1], plateau_top_z_ - 10},
                                    {kTibiaShaftAxis[0], kTibiaShaftAxis[1], -kFar}, kTibiaShaftRadius);
  const double tuberosity = sdf::ellipsoid(p, {0, -16, plateau_top_z_ - 24}, {10, 6, 10});
  return sdf::smoothUnion(sdf::smoothUnion(plateau, shaft, 10.0), tuberosity, 4.0);
}

double KneeAnatomy::fibulaSdf(const Vec3& p) const {
  const double head = sdf::ellipsoid(p, fibula_head_, kFibulaHeadRadii);
  const double shaft =
      sdf::capsule(p, fibula_head_, {fibula_head_[0] - 2, fibula_head_[1] + 1, -kFar}, kFibulaShaftRadius);
  return sdf::smoothUnion(head, shaft, 6.0);
}

double KneeAnatomy::patellaSdf(const Vec3& p) const { return sdf::ellipsoid(p, patella_centre_, kPatellaRadii); }

double KneeAnatomy::boneSdf(Bone bone, const Vec3& p) const {
  switch (bone) {
    case Bone::Femur:
      return femurSdf(p);
    case Bone::Tibia:
      return tibiaSdf(p);
    case Bone::Fibula:
      return fibulaSdf(p);
    case Bone::Patella:
      return patellaSdf(p);
  }
  return kFar;
}

void KneeAnatomy::placeBones(const AnatomyParams& params) {
  // The condyles' lowest point is exact for an axis-aligned ellipsoid.
  const double condyle_bottom = kMedialCondyle[2] - kCondyleRadii[2];
  plateau_top_z_ = condyle_bottom - params.femur_tibia_gap_mm;

  // Fibula head: slide it posterolaterally away from the tibia until the narrowest
  // gap (measured with the tibia's distance field) is the joint width.
  const Vec3 fibula_start{0, 8, plateau_top_z_ - 24};
  const Vec3 fibula_dir = normalized(Vec3{-0.8, 0.6, 0});
  auto fibula_gap = [&](double t) {
    fibula_head_ = fibula_start + t * fibula_dir;
    double gap = std::numeric_limits<double>::max();
    for (const Vec3& q : ellipsoidSurface(fibula_head_, kFibulaHeadRadii)) gap = std::min(gap, tibiaSdf(q));
    for (double z = fibula_head_[2]; z > fibula_head_[2] - 40; z -= 1.0)
      for (int a = 0; a < 24; ++a) {
        const double phi = 2 * M_PI * a / 24;
        const double f = (fibula_head_[2] - z) / (fibula_head_[2] + kFar);
        const Vec3 axis{fibula_head_[0] - 2 * f, fibula_head_[1] + f, z};
        gap = std::min(gap, tibiaSdf({axis[0] + kFibulaShaftRadius * std::cos(phi),
                                      axis[1] + kFibulaShaftRadius * std::sin(phi), z}));
      }
    return gap;
  };
  fibula_head_ = fibula_start + solveGap(fibula_gap, params.tibia_fibula_gap_mm, 80.0) * fibula_dir;

  // Patella: slide it forward (−y) from the femur until the gap behind it is right.
  const Vec3 patella_start{0, 0, 18};
  auto patella_gap = [&](double t) {
    const Vec3 c = patella_start + t * Vec3{0, -1, 0};
    double gap = std::numeric_limits<double>::max();
    for (const Vec3& q : ellipsoidSurface(c, kPatellaRadii)) gap = std::min(gap, femurSdf(q));
    return gap;
  };
  patella_centre_ = patella_start + solveGap(patella_gap, params.femur_patella_gap_mm, 80.0) * Vec3{0, -1, 0};
}

void KneeAnatomy::computeBounds() {
  // Sample each bone's field on a 2 mm grid over the whole leg and keep the points
  // near or inside the bone, with a margin for the sampling step.
  for (int b = 0; b < kBoneCount; ++b) {
    Box box{{kFar, kFar, kFar}, {-kFar, -kFar, -kFar}};
    for (double z = -120; z <= 120; z += 2.0)
      for (double y = -100; y <= 100; y += 2.0)
        for (double x = -100; x <= 100; x += 2.0) {
          const Vec3 p{x, y, z};
          if (boneSdf(static_cast<Bone>(b), p) > 2.0) continue;
          for (int a = 0; a < 3; ++a) {
            box.lo[a] = std::min(box.lo[a], p[a] - 3.0);
            box.hi[a] = std::max(box.hi[a], p[a] + 3.0);
          }
        }
    bounds_[b] = box;
  }
}

double KneeAnatomy::corticalThickness(Bone bone, const Vec3& p) const {
  switch (bone) {
    case Bone::Femur:
      return 1.2 + 1.8 * sdf::smoothstep(25, 45, p[2]);
    case Bone::Tibia:
      return 1.2 + 1.5 * sdf::smoothstep(plateau_top_z_ - 16, plateau_top_z_ - 36, p[2]);
    case Bone::Fibula:
      return 1.3 + 0.7 * sdf::smoothstep(fibula_head_[2] - 8, fibula_head_[2] - 18, p[2]);
    case Bone::Patella:
      return 1.3;
  }
  return 1.0;
}

bool KneeAnatomy::inMedullaryCanal(Bone bone, const Vec3& p) const {
  const double margin = corticalThickness(bone, p) + 2.5;
  if (bone == Bone::Femur && p[2] > 38)
    return std::hypot(p[0] - kShaftAxis[0], p[1] - kShaftAxis[1]) < kFemurShaftRadius - margin;
  if (bone == Bone::Tibia && p[2] < plateau_top_z_ - 30)
    return std::hypot(p[0] - kTibiaShaftAxis[0], p[1] - kTibiaShaftAxis[1]) < kTibiaShaftRadius - margin;
  return false;
}

double KneeAnatomy::skinSdf(const Vec3& p) const { return sdf::ellipse(p[0], p[1], 0, 2, 72, 64); }
double KneeAnatomy::muscleSdf(const Vec3& p) const { return sdf::ellipse(p[0], p[1], 0, 2, 66, 58); }

bool KneeAnatomy::inFatPad(const Vec3& p) const {
  return sdf::ellipsoid(p, {0, -20, plateau_top_z_ + 2}, {14, 6, 7}) < 0;
}

double KneeAnatomy::legOffsetMm() { return 84.0; }  // skin half-width 72 mm: 24 mm between the legs

double KneeAnatomy::tableSdf(const Vec3& p, int legs) const {
  // A cradle: a 4 mm shell of a cylinder whose lowest line is 6 mm below the skin.
  // One leg: radius 150 mm, 170 mm wide. Two legs: radius 600 mm, 340 mm wide, and
  // lowered so that it stays 6 mm below each leg where the legs are lowest.
  constexpr double kThickness = 4, kSkinBottomY = 2 + 64, kClearance = 6;
  const double radius = legs == 2 ? 600 : 150, half_width = legs == 2 ? 170 : 85;
  const double x = legs == 2 ? legOffsetMm() : 0;
  const double rise = radius - std::sqrt(radius * radius - x * x);
  const double top_y = kSkinBottomY + kClearance + rise;
  const double r = std::hypot(p[0], p[1] - (top_y - radius));
  const double shell = std::abs(r - (radius + 0.5 * kThickness)) - 0.5 * kThickness;
  return std::max(shell, std::abs(p[0]) - half_width);
}

}  // namespace osteon::phantom
