// Proximity queries on the default phantom's four bones (Taubin-smoothed), at full
// resolution and simplified to 20 %: BVH build; distance-field build; all-pairs
// distance with nearest points; contact enumeration, penetration depth and overlap
// volume with the patella pushed into the femur. Each update
// moves bones by a small random step (a random walk of ≤ 0.2 mm and ≤ 0.2° about
// each bone's centre, pulled back towards its start), as a drag does frame by
// frame; the counters give the median, 90th percentile and maximum per update.
// Run: build/bench/collision_bench

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include "collision/Penetration.h"
#include "collision/ProximityEngine.h"
#include "mesh/BoneMeshing.h"
#include "phantom/KneePhantom.h"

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

BENCHMARK_MAIN();
