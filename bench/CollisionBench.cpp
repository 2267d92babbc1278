// Proximity queries on the default phantom's four bones (Taubin-smoothed), at full
// resolution and simplified to 20 %: BVH build; distance-field build; all-pairs
// distance with nearest points; contact enumeration, penetration depth and overlap
// volume with the patella pushed into the femur. Each update
// moves bones by a small random step (a random walk of ≤ 0.2 mm and ≤ 0.2° about
// each bone's centre, pulled back towards its start), as a drag does frame by
// frame; the counters give the median, 90th percentile and maximum per update.
// Then motions users make, named MOTION/CASE, each update timed against the FCL
// peer (FclProximityPeer.h) on the same poses, with counters p50_ms, p90_ms,
// p99_ms, peer_p50_ms, peer_p99_ms, ratio_p99 (the peer's p99 over ours) and
// max_distance_error_mm (ours against fcl::distance over distances_compared pairs
// apart, every update): `drag` (a bone
// dragged 1 mm an update into contact with its nearest neighbour, 1 mm in, and
// back out) on `knee` (the phantom) and `realct31` (the 31 bones --auto finds in
// ../shared/data's 134-slice CT), at full resolution and, `/viewer`, at the
// viewer's default simplification (20 %).
// Run: build/bench/collision_bench [--benchmark_filter=drag] [--benchmark_format=json]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "FclProximityPeer.h"
#include "collision/Penetration.h"
#include "collision/ProximityEngine.h"
#include "common/Statistics.h"
#include "io/VolumeIO.h"
#include "mesh/BoneMeshing.h"
#include "phantom/KneePhantom.h"
#include "segmentation/Segmenter.h"

namespace osteon::collision {
namespace {

const std::vector<TriangleMesh>& phantomBones(double ratio) {
  static std::map<double, std::vector<TriangleMesh>> cache;
  auto& bones = cache[ratio];
  if (bones.empty()) {
    static const LabelledVolume truth = std::move(phantom::makeKneePhantom(phantom::PhantomParams{})->truth);
    mesh::BoneMeshParams params;
    params.simplification.target_ratio = ratio;
    bones = std::move(mesh::meshBones(truth, params)->meshes);
  }
  return bones;
}

// The bones --auto finds in the real 134-slice CT, meshed as `osteon mesh` does;
// empty without the data.
const std::vector<TriangleMesh>& realCtBones(double ratio) {
  static const LabelledVolume labels = [] {
    auto ct = io::readCtVolume(std::filesystem::path(OSTEON_SHARED_DATA_DIR) / "ct-abdomen-pancreas-512x512x134");
    if (!ct) return LabelledVolume{};
    const segmentation::SegmentationParams params;
    auto prepared = segmentation::prepareCt(ct->volume, params);
    auto result = segmentation::segmentAutomatically(*prepared, params);
    return result ? std::move(result->labels) : LabelledVolume{};
  }();
  static std::map<double, std::vector<TriangleMesh>> cache;
  auto& bones = cache[ratio];
  if (bones.empty() && !labels.table.labels.empty()) {
    mesh::BoneMeshParams params;
    params.simplification.target_ratio = ratio;
    bones = std::move(mesh::meshBones(labels, params)->meshes);
  }
  return bones;
}

double triangles(const std::vector<TriangleMesh>& bones) {
  double n = 0;
  for (const TriangleMesh& m : bones) n += static_cast<double>(m.triangleCount());
  return n;
}

Vec3 centroid(const TriangleMesh& m) {
  Vec3 sum{0, 0, 0};
  for (const Point3f& p : m.positions) sum = sum + Vec3{p[0], p[1], p[2]};
  return (1.0 / static_cast<double>(m.positions.size())) * sum;
}

void build(benchmark::State& state) {
  const auto& bones = phantomBones(state.range(0) / 100.0);
  for (auto _ : state) benchmark::DoNotOptimize(ProximityEngine::create(bones));
  state.counters["triangles"] = triangles(bones);
}

// Every bone's signed distance field, as the first overlap builds it.
void distanceFields(benchmark::State& state) {
  const auto& bones = phantomBones(state.range(0) / 100.0);
  double nodes = 0;
  for (auto _ : state) {
    nodes = 0;
    for (const TriangleMesh& m : bones) {
      std::vector<Vec3> vertices;
      for (const Point3f& p : m.positions) vertices.push_back({p[0], p[1], p[2]});
      std::vector<Triangle> faces;
      for (size_t t = 0; t < m.indices.size(); t += 3)
        faces.push_back({m.indices[t], m.indices[t + 1], m.indices[t + 2]});
      const SolidBone solid(std::move(vertices), std::move(faces));
      const Index3& size = solid.distanceField().size();
      nodes += static_cast<double>(size[0] * size[1] * size[2]);
    }
  }
  state.counters["triangles"] = triangles(bones);
  state.counters["nodes"] = nodes;
}

// One bone's random walk: a small step about its centre, pulled back to its start.
struct Walk {
  Vec3 centre{0, 0, 0}, offset_mm{0, 0, 0};
  Pose pose;

  void step(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    const Vec3 axis{u(rng), u(rng), u(rng)};
    const Mat3 turn = axisAngleRotation(axis, 0.2 * M_PI / 180 * u(rng));
    const Vec3 shift = Vec3{0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)} - 0.1 * (pose.apply(centre) - centre - offset_mm);
    const Vec3 c = pose.apply(centre);  // turn about where the centre is now
    pose.rotation = turn * pose.rotation;
    pose.translation_mm = turn * (pose.translation_mm - c) + c + shift;
  }
};

// state.range(0): % of triangles kept; range(1): 1 = the patella starts 1.5 mm
// inside the femur; range(2): 1 = one bone (at random) moves per update, as when
// a user drags it; 0 = all four do; range(3): 1 = penetration depth and overlap
// volume measured, 0 = crossing triangles only.
void update(benchmark::State& state) {
  const auto& bones = phantomBones(state.range(0) / 100.0);
  ProximityOptions options;
  options.measure_penetration = state.range(3) != 0;
  std::unique_ptr<ProximityEngine> engine = std::move(ProximityEngine::create(bones, options).value());
  std::vector<Walk> walks(bones.size());
  for (size_t b = 0; b < bones.size(); ++b) {
    walks[b].centre = centroid(bones[b]);
    // The patella sits in front of the femur (−y): +4.5 mm pushes it 1.5 mm in.
    if (bones[b].name == "patella") walks[b].offset_mm = state.range(1) ? Vec3{0, 4.5, 0} : Vec3{0, -3, 0};
    walks[b].pose.translation_mm = walks[b].offset_mm;
    engine->setPose(b, walks[b].pose);
  }
  engine->query();  // the first query has no warm start
  std::mt19937 rng(7);
  std::vector<double> ms;
  size_t contacts = 0;
  std::vector<double> depths;
  for (auto _ : state) {
    const size_t dragged = rng() % bones.size();
    for (size_t b = 0; b < bones.size(); ++b)
      if (!state.range(2) || b == dragged) {
        walks[b].step(rng);
        engine->setPose(b, walks[b].pose);
      }
    const auto start = std::chrono::steady_clock::now();
    const ProximityReport r = engine->query();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    contacts = 0;
    double depth = 0;
    for (const PairProximity& p : r.pairs)
      contacts += p.overlapping_triangles.size(), depth = std::max(depth, p.penetration_mm);
    depths.push_back(depth);
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p90_ms"] = ms[ms.size() * 9 / 10];
  state.counters["max_ms"] = ms.back();
  state.counters["triangles"] = triangles(bones);
  state.counters["contacts"] = static_cast<double>(contacts);
  std::sort(depths.begin(), depths.end());
  state.counters["median_depth_mm"] = depths[depths.size() / 2];
}

// Where bone 0 is dragged: towards its nearest neighbour, along the line between
// their nearest points (between their centres where they already touch), and how
// far apart they are at rest.
struct DragLine {
  Vec3 direction{1, 0, 0};
  double gap_mm = 0;
};

DragLine dragLine(const std::vector<TriangleMesh>& bones, const ProximityReport& rest) {
  const PairProximity* nearest = nullptr;
  for (const PairProximity& p : rest.pairs)
    if (p.a == 0 && (!nearest || p.distance_mm < nearest->distance_mm)) nearest = &p;
  DragLine line;
  if (!nearest) return line;
  line.gap_mm = nearest->distance_mm;
  const Vec3 towards =
      line.gap_mm > 0.5 ? nearest->nearest_b - nearest->nearest_a : centroid(bones[nearest->b]) - centroid(bones[0]);
  line.direction = (1.0 / norm(towards)) * towards;
  return line;
}

// (a) Bone 0 (the largest --auto bone, the knee's femur) dragged 1 mm an update
// along its drag line from 59 mm short of 1 mm into its neighbour and back out,
// three times; each update timed in Osteon's engine and in the FCL peer.
void drag(benchmark::State& state, const std::vector<TriangleMesh>& (*bones_at)(double), double ratio) {
  const std::vector<TriangleMesh>& bones = bones_at(ratio);
  if (bones.size() < 2) return state.SkipWithError("data not found");
  std::unique_ptr<ProximityEngine> engine = std::move(ProximityEngine::create(bones).value());
  FclProximityPeer peer(bones);
  const DragLine line = dragLine(bones, engine->query());
  peer.query();
  std::vector<double> ours_ms, peer_ms;
  double max_error = 0, compared = 0;
  auto place = [&](double along_mm) {
    Pose pose;
    pose.translation_mm = along_mm * line.direction;
    engine->setPose(0, pose);
    peer.setPose(0, pose);
  };
  const double start = line.gap_mm + 1 - 60;
  place(start);
  engine->query(), peer.query();
  for (auto _ : state)
    for (int cycle = 0; cycle < 3; ++cycle)
      for (int k = 1; k <= 120; ++k) {
        place(start + (k <= 60 ? k : 120 - k));
        auto t0 = std::chrono::steady_clock::now();
        const ProximityReport r = engine->query();
        auto t1 = std::chrono::steady_clock::now();
        const FclProximityPeer::Result& fcl = peer.query();
        auto t2 = std::chrono::steady_clock::now();
        ours_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        peer_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
        for (size_t i = 0; i < r.pairs.size(); ++i)
          if (!r.pairs[i].overlapping() && !fcl.colliding[i]) {
            max_error = std::max(max_error, std::abs(r.pairs[i].distance_mm - fcl.distance_mm[i]));
            ++compared;
          }
      }
  state.counters["p50_ms"] = percentile(ours_ms, 50);
  state.counters["p90_ms"] = percentile(ours_ms, 90);
  state.counters["p99_ms"] = percentile(ours_ms, 99);
  state.counters["peer_p50_ms"] = percentile(peer_ms, 50);
  state.counters["peer_p99_ms"] = percentile(peer_ms, 99);
  state.counters["ratio_p99"] = percentile(peer_ms, 99) / percentile(ours_ms, 99);
  state.counters["max_distance_error_mm"] = max_error;
  state.counters["distances_compared"] = compared;
  state.counters["bones"] = static_cast<double>(bones.size());
  state.counters["triangles"] = triangles(bones);
  state.counters["updates"] = static_cast<double>(ours_ms.size());
  if (max_error > 1e-6)  // the figures are only worth something if they are right
    state.SkipWithError(("distances differ from fcl::distance by up to " + std::to_string(max_error) + " mm").c_str());
}

void registerMotions() {
  struct Case {
    const char* name;
    const std::vector<TriangleMesh>& (*bones)(double);
    double ratio;
  };
  const Case cases[] = {{"drag/knee", phantomBones, 1.0},
                        {"drag/knee/viewer", phantomBones, 0.2},
                        {"drag/realct31", realCtBones, 1.0},
                        {"drag/realct31/viewer", realCtBones, 0.2}};
  for (const Case& c : cases)
    benchmark::RegisterBenchmark(c.name, drag, c.bones, c.ratio)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
}

constexpr int kUpdates = 2000;
BENCHMARK(build)->Name("BVH build/percent")->Arg(100)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(distanceFields)
    ->Name("distance fields of every bone/percent")
    ->Arg(100)
    ->Arg(20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(update)
    ->Name("all bones move, apart/percent")
    ->Args({100, 0, 0, 1})
    ->Args({20, 0, 0, 1})
    ->Iterations(kUpdates)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Each with depth and volume (…/1) and without (…/0), side by side.
BENCHMARK(update)
    ->Name("all bones move, patella in femur/percent")
    ->Args({100, 1, 0, 1})
    ->Args({100, 1, 0, 0})
    ->Args({20, 1, 0, 1})
    ->Args({20, 1, 0, 0})
    ->Iterations(kUpdates)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(update)
    ->Name("one bone dragged, patella in femur/percent")
    ->Args({100, 1, 1, 1})
    ->Args({100, 1, 1, 0})
    ->Args({20, 1, 1, 1})
    ->Args({20, 1, 1, 0})
    ->Iterations(kUpdates)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace osteon::collision

int main(int argc, char** argv) {
  osteon::collision::registerMotions();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
