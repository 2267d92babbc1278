// Proximity queries on the default phantom's four bones (Taubin-smoothed), at full
// resolution and simplified to 20 %: BVH build, all-pairs distance with nearest
// points, and contact enumeration with two bones overlapping, over many small
// random motions (median and spread). Run: build/bench/collision_bench

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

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

void build(benchmark::State& state) {
  const auto& bones = phantomBones(state.range(0) / 100.0);
  for (auto _ : state) benchmark::DoNotOptimize(ProximityEngine::create(bones));
  state.counters["triangles"] = triangles(bones);
}

// A small random rigid motion: up to 0.5 mm and 0.5° about a random axis.
Pose jiggle(std::mt19937& rng, const Vec3& offset) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double angle = 0.5 * M_PI / 180 * u(rng);
  const double x = u(rng), y = u(rng), z = u(rng), n = std::sqrt(x * x + y * y + z * z) + 1e-12;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c, ax = x / n, ay = y / n, az = z / n;
  Pose p;
  p.rotation = {{{t * ax * ax + c, t * ax * ay - s * az, t * ax * az + s * ay},
                 {t * ax * ay + s * az, t * ay * ay + c, t * ay * az - s * ax},
                 {t * ax * az - s * ay, t * ay * az + s * ax, t * az * az + c}}};
  p.translation_mm = {offset[0] + 0.5 * u(rng), offset[1] + 0.5 * u(rng), offset[2] + 0.5 * u(rng)};
  return p;
}

// state.range(0): % of triangles kept; range(1): 1 = push the patella 1.5 mm into
// the femur; range(2): 1 = only one bone moves per update (a user dragging it),
// 0 = all four do.
void update(benchmark::State& state) {
  const auto& bones = phantomBones(state.range(0) / 100.0);
  std::unique_ptr<ProximityEngine> engine = std::move(ProximityEngine::create(bones).value());
  std::mt19937 rng(7);
  const Vec3 patella_offset = state.range(1) ? Vec3{0, 4.5, 0} : Vec3{0, -3, 0};  // the patella sits in front (−y)
  size_t contacts = 0;
  double min_distance = 1e9;
  for (auto _ : state) {
    const size_t dragged = static_cast<size_t>(rng() % engine->boneCount());
    for (size_t b = 0; b < engine->boneCount(); ++b)
      if (!state.range(2) || b == dragged) engine->setPose(b, jiggle(rng, b == 3 ? patella_offset : Vec3{0, 0, 0}));
    const ProximityReport r = engine->query();
    contacts = 0;
    for (const PairProximity& p : r.pairs) contacts += p.overlapping_triangles.size(), min_distance = std::min(min_distance, p.distance_mm);
  }
  state.counters["triangles"] = triangles(bones);
  state.counters["contacts"] = static_cast<double>(contacts);
}

BENCHMARK(build)->Name("BVH build/percent")->Arg(100)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(update)->Name("all pairs, apart/percent")->Args({100, 0, 0})->Args({20, 0, 0})->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Repetitions(10)->ReportAggregatesOnly(true)->ComputeStatistics("max", [](const std::vector<double>& v) {
      return *std::max_element(v.begin(), v.end());
    });
BENCHMARK(update)->Name("all pairs, patella in femur/percent")->Args({100, 1, 0})->Args({20, 1, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(update)->Name("one bone dragged, patella in femur/percent")->Args({100, 1, 1})->Args({20, 1, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(10)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace osteon::collision

BENCHMARK_MAIN();
