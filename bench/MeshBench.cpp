// Meshing, smoothing and simplification timings. Run:
//   build/bench/mesh_bench [--labels=FILE]
// --labels adds "mesh label file/threads" on that label volume (marching cubes in
// each label's box, found beforehand: what bench/compare-vtk-meshing.py times
// beside VTK) and "label boxes of the label file/threads" (finding them).
// On the default knee phantom's truth labels (512×512×156) and, when
// ../shared/data holds it, on the 10 largest bones --auto finds in the real CT
// (512×512×134), the set docs/benchmarks.md compares with VTK.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/LabelVolumeIO.h"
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
    const std::filesystem::path folder =
        std::filesystem::path(OSTEON_SHARED_DATA_DIR) / "ct-abdomen-pancreas-512x512x134";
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

// The labels' boxes found in every run (as the pipeline does), or once beforehand
// (`boxes_given`: as VTK is given each label cropped to its box in
// bench/compare-vtk-meshing.py; the boxes' own pass is "label boxes").
void meshAll(benchmark::State& state, const LabelledVolume& labels, bool boxes_given = false) {
  if (labels.table.labels.empty()) {
    state.SkipWithError("data not found");
    return;
  }
  const unsigned threads = static_cast<unsigned>(state.range(0));
  const std::vector<LabelBox> boxes = boxes_given ? labelBoxes(labels.image) : std::vector<LabelBox>{};
  size_t n = 0;
  for (auto _ : state)
    n = triangles(boxes_given ? meshLabels(labels.image, labels.table.labels, boxes, threads)
                              : meshLabels(labels, threads));
  state.counters["triangles"] = static_cast<double>(n);
  state.counters["labels"] = static_cast<double>(labels.table.labels.size());
  state.counters["voxels/s"] = benchmark::Counter(static_cast<double>(labels.image.voxels.size()) * state.iterations(),
                                                  benchmark::Counter::kIsRate);
}

void phantomMeshing(benchmark::State& state) { meshAll(state, phantomLabels()); }

void boxes(benchmark::State& state, const LabelledVolume& labels) {
  for (auto _ : state) benchmark::DoNotOptimize(labelBoxes(labels.image, static_cast<unsigned>(state.range(0))));
  state.counters["voxels/s"] = benchmark::Counter(static_cast<double>(labels.image.voxels.size()) * state.iterations(),
                                                  benchmark::Counter::kIsRate);
}

LabelledVolume& labelFile() {
  static LabelledVolume labels;
  return labels;
}
void labelFileMeshing(benchmark::State& state) { meshAll(state, labelFile(), true); }
void labelFileBoxes(benchmark::State& state) { boxes(state, labelFile()); }
void realCtMeshing(benchmark::State& state) { meshAll(state, realCtLabels()); }

// About 0.9 M triangles: the phantom's four bones, twice over (the size of the
// VTK measurement in docs/benchmarks.md).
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

BENCHMARK(phantomMeshing)
    ->Name("mesh phantom labels/threads")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(realCtMeshing)
    ->Name("mesh real-CT 10 bones/threads")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(taubin20)->Name("taubin 20 iterations")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(laplacian20)->Name("laplacian 20 iterations")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(isosurfaceRawCt)
    ->Name("direct isosurface of the phantom CT at 500 HU")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(simplifyTo20Percent)->Name("simplify femur to 20%")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace osteon::mesh

int main(int argc, char** argv) {
  using namespace osteon;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--labels=", 9) != 0) continue;
    auto labels = io::readLabelVolume(argv[i] + 9);
    if (!labels) {
      std::fprintf(stderr, "mesh_bench: %s\n", labels.error().message.c_str());
      return 2;
    }
    mesh::labelFile() = std::move(*labels);
    for (auto [name, run] : {std::pair{"mesh label file/threads", mesh::labelFileMeshing},
                             std::pair{"label boxes of the label file/threads", mesh::labelFileBoxes}})
      benchmark::RegisterBenchmark(name, run)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
    std::copy(argv + i + 1, argv + argc, argv + i);
    --argc, --i;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
