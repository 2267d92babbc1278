#pragma once
// The knee phantom's anatomy as shapes in LPS millimetres, knee centre at the origin:
// x towards the patient's left (medial for this right knee), y posterior, z superior.

#include <array>
#include <string>

#include "common/LabelTable.h"
#include "common/Vec3.h"

namespace osteon::phantom {

enum class Bone { Femur = 0, Tibia = 1, Fibula = 2, Patella = 3 };
inline constexpr int kBoneCount = 4;

struct Box {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  bool contains(const Vec3& p) const {
    return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1] && p[2] >= lo[2] && p[2] <= hi[2];
  }
};

struct AnatomyParams {
  double femur_tibia_gap_mm = 3.0;    // narrowest cartilage space between condyles and plateau
  double femur_patella_gap_mm = 3.5;  // narrowest space behind the patella
  double tibia_fibula_gap_mm = 1.0;   // the proximal tibiofibular joint
};

class KneeAnatomy {
 public:
  explicit KneeAnatomy(const AnatomyParams& params = {});

  // Signed distance to a bone's outer (periosteal) surface, mm.
  double boneSdf(Bone bone, const Vec3& p) const;
  // Cortical shell thickness at p, mm (1–3 mm: thick in shafts, thin at the ends).
  double corticalThickness(Bone bone, const Vec3& p) const;
  // Whether p lies in the fatty medullary canal of a long-bone shaft.
  bool inMedullaryCanal(Bone bone, const Vec3& p) const;
  // A box that holds the bone with a margin of a few mm.
  const Box& bounds(Bone bone) const { return bounds_[static_cast<int>(bone)]; }
  // The height of the tibial plateau's top (its articular surface), mm.
  double plateauTopZ() const { return plateau_top_z_; }

  // Signed distance to the skin, and to the inner edge of the subcutaneous fat.
  double skinSdf(const Vec3& p) const;
  double muscleSdf(const Vec3& p) const;
  // Whether p lies in the infrapatellar (Hoffa's) fat pad.
  bool inFatPad(const Vec3& p) const;
  // Signed distance to the curved scanner table below the leg; with `legs` 2, a
  // flatter, wider table under two legs centred at x = ±legOffsetMm().
  double tableSdf(const Vec3& p, int legs = 1) const;
  // Where the knees' centres lie (x = ±this) when the phantom holds both legs.
  static double legOffsetMm();

  static const char* boneName(Bone bone);
  static Rgb boneColor(Bone bone);

 private:
  double femurSdf(const Vec3& p) const;
  double tibiaSdf(const Vec3& p) const;
  double fibulaSdf(const Vec3& p) const;
  double patellaSdf(const Vec3& p) const;
  void placeBones(const AnatomyParams& params);
  void computeBounds();

  double plateau_top_z_ = -9.0;
  Vec3 fibula_head_{-30, 24, -33};
  Vec3 patella_centre_{0, -30, 18};
  std::array<Box, kBoneCount> bounds_{};
};

}  // namespace osteon::phantom
