// Meshing, smoothing and simplification timings. Run:
//   build/bench/mesh_bench
// On the default knee phantom's truth labels (512×512×156) and, when
// ../shared/data holds it, on the 10 largest bones --auto finds in the real CT
// (512×512×134), the set the README compares with VTK.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "io/VolumeIO.h"
#include "mesh/MarchingCubes.h"
#include "mesh/MeshSmoothing.h"
#include "mesh/Simplification.h"
#include "phantom/KneePhantom.h"
#include "segmentation/Segmenter.h"

namespace osteon::mesh {
namespace {

const LabelledVolume& phantomLabels() {
  static const LabelledVolume labels = std::move(phantom::makeKneePhantom(phantom::PhantomParams{})->truth);
  return labels;
}

// The real CT's ten largest automatic bones; empty without the data.
const LabelledVolume& realCtLabels() {
  static const LabelledVolume labels = [] {
    LabelledVolume out;
    const std::filesystem::path folder = std::filesystem::path(OSTEON_SHARED_DATA_DIR) / "ct-abdomen-pancreas-512x512x134";
    auto ct = io::readCtVolume(folder);
    if (!ct) return out;
    const segmentation::SegmentationParams params;
    auto prepared = segmentation::prepareCt(ct->volume, params);
    auto result = segmentation::segmentAutomatically(*prepared, params);
    out = std::move(result->labels);
    if (out.table.labels.size() > 10) out.table.labels.resize(10);  // bone-1 … bone-10, largest first
    return out;
  }();
  return labels;
}

size_t triangles(const std::vector<TriangleMesh>& meshes) {
  size_t n = 0;
  for (const TriangleMesh& m : meshes) n += m.triangleCount();
  return n;
}

void meshAll(benchmark::State& state, const LabelledVolume& labels) {
  if (labels.table.labels.empty()) {
    state.SkipWithError("data not found");
    return;
  }
  size_t n = 0;
  for (auto _ : state) n = triangles(meshLabels(labels, static_cast<unsigned>(state.range(0))));
  state.counters["triangles"] = static_cast<double>(n);
  state.counters["labels"] = static_cast<double>(labels.table.labels.size());
  state.counters["voxels/s"] = benchmark::Counter(static_cast<double>(labels.image.voxels.size()) * state.iterations(),
                                                  benchmark::Counter::kIsRate);
}

void phantomMeshing(benchmark::State& state) { meshAll(state, phantomLabels()); }
void realCtMeshing(benchmark::State& state) { meshAll(state, realCtLabels()); }

// About 0.9 M triangles: the phantom's four bones, twice over (the size of the
// VTK measurement in the README).
TriangleMesh phantomBonesTwice() {
  TriangleMesh all;
  for (int copy = 0; copy < 2; ++copy)
    for (const TriangleMesh& m : meshLabels(phantomLabels())) {
      const uint32_t base = static_cast<uint32_t>(all.positions.size());
      all.positions.insert(all.positions.end(), m.positions.begin(), m.positions.end());
      for (uint32_t i : m.indices) all.indices.push_back(base + i);
    }
  return all;
}

void smoothing(benchmark::State& state, SmoothingMethod method) {
  const TriangleMesh surface = phantomBonesTwice();
  MeshSmoothingParams params;
  params.method = method;
  params.iterations = 20;
  for (auto _ : state) {
    state.PauseTiming();
    TriangleMesh m = surface;
    state.ResumeTiming();
    if (!smoothMesh(m, params)) state.SkipWithError("bad smoothing parameters");
  }
  state.counters["triangles"] = static_cast<double>(surface.triangleCount());
}
void taubin20(benchmark::State& state) { smoothing(state, SmoothingMethod::Taubin); }
void laplacian20(benchmark::State& state) { smoothing(state, SmoothingMethod::Laplacian); }

void isosurfaceRawCt(benchmark::State& state) {
  static const CtVolume ct = std::move(phantom::makeKneePhantom(phantom::PhantomParams{})->ct);
  size_t n = 0;
  for (auto _ : state) n = isosurface(ct, 500.0f).triangleCount();
  state.counters["triangles"] = static_cast<double>(n);
}

void simplifyTo20Percent(benchmark::State& state) {
  const TriangleMesh femur = meshLabels(phantomLabels())[0];
  double error = 0;
  for (auto _ : state) {
    state.PauseTiming();
    TriangleMesh m = femur;
    state.ResumeTiming();
    error = simplifyMesh(m, {0.2, 0.0})->error_mm;
  }
  state.counters["triangles"] = static_cast<double>(femur.triangleCount());
  state.counters["error_mm"] = error;
}

BENCHMARK(phantomMeshing)->Name("mesh phantom labels/threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(realCtMeshing)->Name("mesh real-CT 10 bones/threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(taubin20)->Name("taubin 20 iterations")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(laplacian20)->Name("laplacian 20 iterations")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(isosurfaceRawCt)->Name("direct isosurface of the phantom CT at 500 HU")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(simplifyTo20Percent)->Name("simplify femur to 20%")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace osteon::mesh

BENCHMARK_MAIN();
