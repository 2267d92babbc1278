#pragma once
// The built-in default data: a synthetic knee CT with its ground truth.
// Defaults follow the knee CT of the paper Osteon reproduces: 512×512 pixels,
// 156 slices 0.675 mm apart, a 180 mm field of view.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "common/BoneSeeds.h"
#include "common/Expected.h"
#include "common/LabelTable.h"
#include "common/Pose.h"
#include "common/Progress.h"
#include "common/Volume.h"
#include "phantom/KneeAnatomy.h"

namespace osteon::phantom {

struct PhantomParams {
  Index3 size{512, 512, 156};                  // voxels along x, y, z
  Vec3 field_of_view_mm{180.0, 180.0, 105.3};  // extent covered when spacing_mm is 0
  Vec3 spacing_mm{0, 0, 0};                    // voxel spacing; 0 on an axis = field of view / size
  uint64_t seed = 1;                           // same seed, same phantom, on any machine and thread count
  double noise_sigma_hu = 30.0;                // Gaussian noise added after the blur, HU
  double blur_sigma_mm = 0.5;                  // partial-volume blur (scanner PSF), mm; 0 = none
  int seeds_per_bone = 3;                      // seeds written per bone, spread over its slices
  int speck_count = 8;                         // bright noise specks in the muscle
  // 1: one right knee. 2: both knees side by side (the right one and its mirror
  // image), one table under both; size[0] and field_of_view_mm[0] are then per leg.
  int legs = 1;
  // Variants that reproduce what real scans do to bone (docs/phantom.md: variants).
  double cortex_thickness_scale = 1.0;  // thin cortex: osteoporosis, epiphyses, 3 mm partial volume
  double cortex_hu_scale = 1.0;         // dim cortex (low dose, thick slices): its excess over muscle scaled
  double cortex_gap_fraction = 0.0;     // broken cortex: where 2 mm value noise is below this, the shell is trabecular
  bool contrast_vessel = false;         // a 350 HU popliteal artery against the femur's back
  // A tibial plateau fracture (PlateauFracture.h): two displaced fragments, labels 5 and 6. One knee only.
  bool fracture = false;
  double fracture_gap_mm = 0.3;    // the bone a fracture line takes; the displacement opens it 1.5 mm more
  bool fracture_displaced = true;  // false: the fragments where they broke off (KneePhantom::injuries moves them)
  AnatomyParams anatomy;

  VolumeGeometry geometry() const;  // centred on the knee, identity direction
};
std::ostream& operator<<(std::ostream& out, const PhantomParams& params);

// Tissue classes of the noise-free phantom, one per voxel.
enum class Tissue : uint8_t { Air, Fat, Muscle, Cartilage, Cortical, Trabecular, Marrow, Table, Speck, Vessel };
inline constexpr int kTissueCount = 10;
const char* tissueName(Tissue tissue);

// The pose that puts a displaced fragment back where it broke off (placements:
// world = pose.apply(the fragment as segmented)).
struct FragmentReduction {
  std::string name;
  Pose pose;
};

struct KneePhantom {
  CtVolume ct;                            // int16 HU, blurred and noisy
  LabelledVolume truth;                   // femur = 1, tibia = 2, fibula = 3, patella = 4; the left knee 5–8,
                                          // or the fracture's fragments 5 and 6
  Volume<uint8_t> tissue;                 // a Tissue per voxel
  std::vector<BoneSeeds> seeds;           // voxel centres in mid-cortex, per bone
  std::vector<BoneSeeds> interior_seeds;  // one per bone at its deepest point (marrow or trabecular bone)
  std::vector<Vec3> speck_centres_lps_mm;
  std::vector<FragmentReduction> reductions;  // with a fracture: each fragment's truth reduction
  std::vector<FragmentReduction> injuries;    // and the pose that displaces it as the injury did (fracture_displaced
                                              // false; else none)
};

// Errors name the parameter at fault.
Status validate(const PhantomParams& params);

Expected<KneePhantom> makeKneePhantom(const PhantomParams& params, const ProgressFn& progress = {});

}  // namespace osteon::phantom
