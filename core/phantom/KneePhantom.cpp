#include "phantom/KneePhantom.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>
#include <ostream>
#include <random>
#include <string>

#include "common/DistanceTransform.h"
#include "common/Parallel.h"
#include "phantom/GaussianBlur.h"
#include "phantom/PlateauFracture.h"
#include "phantom/ValueNoise.h"

namespace osteon::phantom {
namespace {

constexpr double kSpeckRadiusMm = 0.8;
constexpr double kSpeckHu = 2200;

struct Sample {
  Tissue tissue = Tissue::Air;
  uint8_t label = 0;
  float hu = -1000;
};

// Classifies one point of the noise-free phantom and gives its HU before blur.
class Rasterizer {
 public:
  Rasterizer(const KneeAnatomy& anatomy, const PlateauFracture* fracture, const std::vector<Vec3>& specks,
             uint64_t seed, const PhantomParams& params)
      : anatomy_(anatomy),
        fracture_(fracture),
        specks_(specks),
        texture_(splitMix64(seed)),
        coarse_(splitMix64(seed + 1)),
        gaps_(splitMix64(seed + 4)),
        params_(params) {}

  // With two legs the right knee lies at x < 0 and the left one, its mirror image,
  // at x > 0; each is sampled in its own knee's coordinates, the table in the room's.
  Sample at(const Vec3& room) const {
    if (params_.legs == 1) return atKnee(room, room);
    const double offset = KneeAnatomy::legOffsetMm();
    const bool left = room[0] > 0;
    const Vec3 knee{left ? offset - room[0] : room[0] + offset, room[1], room[2]};
    Sample s = atKnee(knee, room);
    if (left && s.label != 0) s.label = static_cast<uint8_t>(s.label + kBoneCount);
    return s;
  }

 private:
  Sample atKnee(const Vec3& p, const Vec3& room) const {
    Sample s;
    if (anatomy_.skinSdf(p) > 0) {
      if (anatomy_.tableSdf(room, params_.legs) <= 0) {
        s.tissue = Tissue::Table;
        s.hu = static_cast<float>(450 + 260 * (texture_.fractal(p, 2.0) - 0.5));
      }
      return s;
    }
    double nearest[kBoneCount];
    for (int b = 0; b < kBoneCount; ++b) {
      const Bone bone = static_cast<Bone>(b);
      nearest[b] = !anatomy_.bounds(bone).contains(p) ? 1e3
                   : fracture_ && bone == Bone::Tibia ? fracture_->remainingTibiaSdf(p)
                                                      : anatomy_.boneSdf(bone, p);
      if (nearest[b] <= 0) return inBone(bone, static_cast<uint8_t>(b + 1), nearest[b], p);
    }
    if (fracture_)
      for (int f = 0; f < PlateauFracture::kFragmentCount; ++f) {
        Vec3 intact;
        const double d = fracture_->fragmentSdf(f, p, &intact);
        if (d <= 0) return inBone(Bone::Tibia, static_cast<uint8_t>(kBoneCount + 1 + f), d, intact);
        nearest[1] = std::min(nearest[1], d);  // the joint spaces see every piece of the tibia
      }
    for (const Vec3& c : specks_)
      if (norm(p - c) <= kSpeckRadiusMm) {
        s.tissue = Tissue::Speck;
        s.hu = static_cast<float>(kSpeckHu);
        return s;
      }
    if (params_.contrast_vessel && inPoplitealArtery(p)) {
      s.tissue = Tissue::Vessel;
      s.hu = static_cast<float>(350 + 20 * (texture_.at(p, 2.0) - 0.5));
      return s;
    }
    const double femur = nearest[0], tibia = nearest[1], patella = nearest[3];
    if (femur < 5.5 && (tibia < 5.5 || patella < 5.5)) {
      s.tissue = Tissue::Cartilage;  // the joint spaces
      s.hu = static_cast<float>(95 + 20 * (texture_.at(p, 2.0) - 0.5));
    } else if (anatomy_.muscleSdf(p) > 0 || anatomy_.inFatPad(p)) {
      s.tissue = Tissue::Fat;
      s.hu = static_cast<float>(-100 + 20 * (texture_.at(p, 3.0) - 0.5));
    } else {
      s.tissue = Tissue::Muscle;
      s.hu = static_cast<float>(50 + 20 * (coarse_.at(p, 4.0) - 0.5));
    }
    return s;
  }

  // Inside `bone` (or a fragment of it), `sdf` from its surface; its tissue is that
  // of the intact bone at `intact` (where a displaced fragment's point came from).
  Sample inBone(Bone bone, uint8_t label, double sdf, const Vec3& intact) const {
    Sample s;
    s.label = label;
    const bool in_gap = params_.cortex_gap_fraction > 0 && gaps_.at(intact, 2.0) < params_.cortex_gap_fraction;
    if (sdf > -anatomy_.corticalThickness(bone, intact) * params_.cortex_thickness_scale && !in_gap) {
      s.tissue = Tissue::Cortical;
      const double hu = std::clamp(1450 + 900 * (coarse_.fractal(intact, 3.0) - 0.5), 1000.0, 1900.0);
      s.hu = static_cast<float>(50 + params_.cortex_hu_scale * (hu - 50));
    } else if (anatomy_.inMedullaryCanal(bone, intact)) {
      s.tissue = Tissue::Marrow;
      s.hu = static_cast<float>(-20 + 60 * (texture_.at(intact, 2.0) - 0.5));
    } else {
      // Porous trabecular bone: contrast-stretched noise spanning 100–400 HU, so a
      // bone threshold around 200–300 HU leaves holes inside the bone.
      const double n = std::clamp(0.5 + 2.4 * (texture_.fractal(intact, 1.6) - 0.5), 0.0, 1.0);
      s.tissue = Tissue::Trabecular;
      s.hu = static_cast<float>(100 + 300 * n);
    }
    return s;
  }

  // Behind the femoral shaft (axis (0, 2), radius 13 mm), touching its back.
  static bool inPoplitealArtery(const Vec3& p) { return p[2] > 20 && std::hypot(p[0], p[1] - 18.0) <= 3.0; }

  const KneeAnatomy& anatomy_;
  const PlateauFracture* fracture_;  // none: the tibia is whole
  const std::vector<Vec3>& specks_;
  ValueNoise texture_, coarse_, gaps_;
  const PhantomParams& params_;
};

std::string boneLabelName(int label_index) {
  const std::string name = KneeAnatomy::boneName(static_cast<Bone>(label_index % kBoneCount));
  return label_index < kBoneCount ? name : name + "-left";
}

// Bright specks in muscle, well away from bone and fat, and from each other.
std::vector<Vec3> placeSpecks(const KneeAnatomy& anatomy, const VolumeGeometry& g, int count, uint64_t seed) {
  std::mt19937_64 rng(splitMix64(seed + 2));
  const Vec3 lo = g.indexToLps({0, 0, 0});
  const Vec3 hi = g.indexToLps({double(g.size[0] - 1), double(g.size[1] - 1), double(g.size[2] - 1)});
  std::uniform_real_distribution<double> ux(lo[0], hi[0]), uy(lo[1], hi[1]), uz(lo[2] + 3, hi[2] - 3);
  std::vector<Vec3> specks;
  for (int attempt = 0; attempt < 100000 && static_cast<int>(specks.size()) < count; ++attempt) {
    const Vec3 p{ux(rng), uy(rng), uz(rng)};
    if (anatomy.muscleSdf(p) > -6) continue;
    bool ok = true;
    for (int b = 0; b < kBoneCount && ok; ++b) ok = anatomy.boneSdf(static_cast<Bone>(b), p) > 8;
    for (const Vec3& c : specks) ok = ok && norm(p - c) > 12;
    if (ok) specks.push_back(p);
  }
  return specks;
}

// `per_bone` seeds per bone on voxel centres well inside the cortical shell, on
// slices spread over the bone's extent.
std::vector<BoneSeeds> pickSeeds(const Volume<uint8_t>& tissue, const LabelImage& labels, const LabelTable& names,
                                 int per_bone, uint64_t seed) {
  const VolumeGeometry& g = labels.geometry;
  std::mt19937_64 rng(splitMix64(seed + 3));
  std::vector<BoneSeeds> out;
  for (const LabelInfo& info : names.labels) {
    const uint8_t label = info.value;
    BoneSeeds bone{info.name, {}, info.color};
    std::vector<int64_t> slices;
    for (int64_t k = 0; k < g.size[2]; ++k) {
      bool has = false;
      for (int64_t n = 0; n < g.size[0] * g.size[1] && !has; ++n)
        has = labels.voxels[static_cast<size_t>(k * g.size[0] * g.size[1] + n)] == label;
      if (has) slices.push_back(k);
    }
    for (int s = 0; s < per_bone && !slices.empty(); ++s) {
      const int64_t k = slices[static_cast<size_t>((s + 0.5) / per_bone * slices.size())];
      // Cortical voxels of this bone whose in-plane neighbours are cortical too.
      std::vector<Index3> candidates;
      auto cortical = [&](int64_t i, int64_t j) {
        return labels.at(i, j, k) == label && tissue.at(i, j, k) == static_cast<uint8_t>(Tissue::Cortical);
      };
      for (int64_t j = 1; j + 1 < g.size[1]; ++j)
        for (int64_t i = 1; i + 1 < g.size[0]; ++i)
          if (cortical(i, j) && cortical(i - 1, j) && cortical(i + 1, j) && cortical(i, j - 1) && cortical(i, j + 1))
            candidates.push_back({i, j, k});
      if (candidates.empty()) continue;
      const Index3 v = candidates[std::uniform_int_distribution<size_t>(0, candidates.size() - 1)(rng)];
      bone.points_lps_mm.push_back(g.indexToLps({double(v[0]), double(v[1]), double(v[2])}));
    }
    out.push_back(std::move(bone));
  }
  return out;
}

// One seed per bone at the voxel farthest from anything that is not bone: where a
// user clicks "in the middle of the bone".
std::vector<BoneSeeds> deepestPoints(const LabelImage& labels, const LabelTable& names) {
  Volume<uint8_t> bone(labels.geometry, 0);
  for (size_t v = 0; v < bone.voxels.size(); ++v) bone.voxels[v] = labels.voxels[v] != 0;
  const std::vector<float> depth = squaredDistanceToOutside(bone);
  std::vector<float> best(256, -1.0f);
  std::vector<int64_t> where(256, -1);
  for (size_t v = 0; v < depth.size(); ++v) {
    const uint8_t l = labels.voxels[v];
    if (l != 0 && depth[v] > best[l]) best[l] = depth[v], where[l] = static_cast<int64_t>(v);
  }
  const VolumeGeometry& g = labels.geometry;
  std::vector<BoneSeeds> out;
  for (const LabelInfo& info : names.labels) {
    BoneSeeds seeds{info.name, {}, info.color};
    if (const int64_t v = where[info.value]; v >= 0) {
      const Index3 p = g.indexOf(v);
      seeds.points_lps_mm.push_back(g.indexToLps({double(p[0]), double(p[1]), double(p[2])}));
    }
    out.push_back(std::move(seeds));
  }
  return out;
}

}  // namespace

VolumeGeometry PhantomParams::geometry() const {
  VolumeGeometry g;
  g.size = size;
  g.size[0] *= legs;
  for (int a = 0; a < 3; ++a) {
    g.spacing_mm[a] = spacing_mm[a] > 0 ? spacing_mm[a] : field_of_view_mm[a] / static_cast<double>(size[a]);
    // Centre the grid on the knee: voxel centres symmetric about the origin.
    g.origin_lps_mm[a] = -0.5 * static_cast<double>(g.size[a] - 1) * g.spacing_mm[a];
  }
  return g;
}

std::ostream& operator<<(std::ostream& out, const PhantomParams& p) {
  const VolumeGeometry g = p.geometry();
  return out << "phantom: size " << p.size[0] << "x" << p.size[1] << "x" << p.size[2] << ", spacing " << g.spacing_mm[0]
             << "x" << g.spacing_mm[1] << "x" << g.spacing_mm[2] << " mm, seed " << p.seed << ", " << p.legs
             << (p.legs == 1 ? " leg" : " legs") << ", noise " << p.noise_sigma_hu << " HU, blur " << p.blur_sigma_mm
             << " mm, " << p.seeds_per_bone << " seeds/bone, " << p.speck_count << " specks, gaps femur-tibia "
             << p.anatomy.femur_tibia_gap_mm << " / femur-patella " << p.anatomy.femur_patella_gap_mm
             << " / tibia-fibula " << p.anatomy.tibia_fibula_gap_mm << " mm"
             << (p.fracture
                     ? ", tibial plateau fracture (gap " + std::to_string(p.fracture_gap_mm).substr(0, 4) + " mm)"
                     : std::string());
}

const char* tissueName(Tissue tissue) {
  static constexpr const char* kNames[] = {"air",        "fat",    "muscle", "cartilage", "cortical",
                                           "trabecular", "marrow", "table",  "speck",     "vessel"};
  return kNames[static_cast<int>(tissue)];
}

Status validate(const PhantomParams& p) {
  for (int a = 0; a < 3; ++a) {
    if (p.size[a] < 8 || p.size[a] > 4096) return badInput("phantom.size: each axis must be 8 to 4096 voxels");
    if (p.spacing_mm[a] < 0) return badInput("phantom.spacing_mm: must be positive, or 0 to derive it");
    if (!(p.field_of_view_mm[a] > 0)) return badInput("phantom.field_of_view_mm: must be positive");
  }
  if (p.noise_sigma_hu < 0) return badInput("phantom.noise_sigma_hu: must not be negative");
  if (p.blur_sigma_mm < 0) return badInput("phantom.blur_sigma_mm: must not be negative");
  if (p.seeds_per_bone < 1) return badInput("phantom.seeds_per_bone: must be at least 1");
  if (p.speck_count < 0) return badInput("phantom.speck_count: must not be negative");
  if (p.legs != 1 && p.legs != 2) return badInput("phantom.legs: must be 1 or 2");
  if (!(p.cortex_thickness_scale > 0) || p.cortex_thickness_scale > 2)
    return badInput("phantom.cortex_thickness_scale: must be in (0, 2]");
  if (!(p.cortex_hu_scale > 0) || p.cortex_hu_scale > 2) return badInput("phantom.cortex_hu_scale: must be in (0, 2]");
  if (p.cortex_gap_fraction < 0 || p.cortex_gap_fraction > 0.9)
    return badInput("phantom.cortex_gap_fraction: must be in [0, 0.9]");
  if (p.fracture && p.legs != 1) return badInput("phantom.fracture: one knee only (phantom.legs 1)");
  if (!(p.fracture_gap_mm >= 0.1) || p.fracture_gap_mm > 5)
    return badInput("phantom.fracture_gap_mm: must be in [0.1, 5]");
  return {};
}

Expected<KneePhantom> makeKneePhantom(const PhantomParams& params, const ProgressFn& progress) {
  if (Status s = validate(params); !s) return s.error();
  const VolumeGeometry g = params.geometry();
  const KneeAnatomy anatomy(params.anatomy);

  const std::optional<PlateauFracture> fracture =
      params.fracture
          ? std::optional<PlateauFracture>(std::in_place, anatomy, params.fracture_gap_mm, params.fracture_displaced)
          : std::nullopt;

  KneePhantom phantom;
  phantom.speck_centres_lps_mm = placeSpecks(anatomy, g, params.speck_count, params.seed);
  const Rasterizer rasterizer(anatomy, fracture ? &*fracture : nullptr, phantom.speck_centres_lps_mm, params.seed,
                              params);

  std::vector<float> hu(static_cast<size_t>(g.voxelCount()));
  phantom.tissue = Volume<uint8_t>(g);
  phantom.truth.image = LabelImage(g);
  std::atomic<int64_t> slices_done{0};
  std::mutex progress_mutex;
  parallelFor(0, g.size[2], [&](int64_t k) {
    for (int64_t j = 0; j < g.size[1]; ++j)
      for (int64_t i = 0; i < g.size[0]; ++i) {
        const Sample s = rasterizer.at(g.indexToLps({double(i), double(j), double(k)}));
        const size_t o = static_cast<size_t>(g.offset(i, j, k));
        hu[o] = s.hu;
        phantom.tissue.voxels[o] = static_cast<uint8_t>(s.tissue);
        phantom.truth.image.voxels[o] = s.label;
      }
    std::lock_guard<std::mutex> lock(progress_mutex);
    report(progress, "phantom: anatomy", 0.8 * static_cast<double>(++slices_done) / g.size[2]);
  });

  report(progress, "phantom: partial-volume blur", 0.8);
  gaussianBlur(hu, g, params.blur_sigma_mm);
  report(progress, "phantom: noise", 0.9);

  phantom.ct = CtVolume(g);
  parallelFor(0, g.size[2], [&](int64_t k) {
    // One generator per slice, seeded from (seed, slice): independent of threading.
    std::mt19937_64 rng(splitMix64(params.seed * 0x100000001b3ULL + static_cast<uint64_t>(k)));
    std::normal_distribution<float> noise(0.0f, static_cast<float>(params.noise_sigma_hu));
    const size_t begin = static_cast<size_t>(k * g.size[0] * g.size[1]);
    const size_t end = begin + static_cast<size_t>(g.size[0] * g.size[1]);
    for (size_t o = begin; o < end; ++o) {
      const float v = hu[o] + (params.noise_sigma_hu > 0 ? noise(rng) : 0.0f);
      phantom.ct.voxels[o] = static_cast<int16_t>(std::clamp(std::nearbyint(v), -1024.0f, 3071.0f));
    }
  });

  for (int b = 0; b < kBoneCount * params.legs; ++b)
    phantom.truth.table.labels.push_back(
        {static_cast<uint8_t>(b + 1), boneLabelName(b), KneeAnatomy::boneColor(static_cast<Bone>(b % kBoneCount))});
  if (fracture)
    for (int f = 0; f < PlateauFracture::kFragmentCount; ++f) {
      phantom.truth.table.labels.push_back({static_cast<uint8_t>(kBoneCount + 1 + f), PlateauFracture::fragmentName(f),
                                            PlateauFracture::fragmentColor(f)});
      phantom.reductions.push_back({PlateauFracture::fragmentName(f), fracture->reduction(f)});
      phantom.injuries.push_back({PlateauFracture::fragmentName(f), fracture->injury(f)});
    }
  phantom.seeds =
      pickSeeds(phantom.tissue, phantom.truth.image, phantom.truth.table, params.seeds_per_bone, params.seed);
  phantom.interior_seeds = deepestPoints(phantom.truth.image, phantom.truth.table);
  if (params.legs == 2) {  // the specks lie in both knees, mirrored
    std::vector<Vec3> both;
    const double offset = KneeAnatomy::legOffsetMm();
    for (const Vec3& c : phantom.speck_centres_lps_mm) {
      both.push_back({c[0] - offset, c[1], c[2]});
      both.push_back({offset - c[0], c[1], c[2]});
    }
    phantom.speck_centres_lps_mm = both;
  }
  report(progress, "phantom: done", 1.0);
  return phantom;
}

}  // namespace osteon::phantom
