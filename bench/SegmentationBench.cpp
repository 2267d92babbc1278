// Per-stage timings of the segmentation on the default knee phantom
// (512×512×156), with the process's peak memory. Run:
//   build/bench/segmentation_bench
// The phantom is generated once, before the first benchmark.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "phantom/KneePhantom.h"
#include "segmentation/BodyMask.h"
#include "segmentation/Segmenter.h"
#include "segmentation/Smoothing.h"

namespace osteon::segmentation {
namespace {

const phantom::KneePhantom& defaultPhantom() {
  static const phantom::KneePhantom phantom = std::move(*phantom::makeKneePhantom(phantom::PhantomParams{}));
  return phantom;
}

const PreparedCt& preparedPhantom() {
  static const PreparedCt prepared = std::move(*prepareCt(defaultPhantom().ct, SegmentationParams{}));
  return prepared;
}

void reportPeakMemory(benchmark::State& state) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void smoothing(benchmark::State& state) {
  const CtVolume& ct = defaultPhantom().ct;
  for (auto _ : state) benchmark::DoNotOptimize(smoothCt(ct, SegmentationParams{}.smoothing));
  reportPeakMemory(state);
}

void bodyMaskStage(benchmark::State& state) {
  const CtVolume& smoothed = preparedPhantom().smoothed;
  for (auto _ : state) benchmark::DoNotOptimize(bodyMask(smoothed, bodyMaskOptions(SegmentationParams{})));
  reportPeakMemory(state);
}

void seedSearch(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(findAllSeeds(preparedPhantom(), SegmentationParams{}));
  reportPeakMemory(state);
}

// Growth, propagation, splitting, contours, filling, clean-up and labels from the
// phantom's own seeds; the result's stage timings become counters.
void seededLabelling(benchmark::State& state) {
  for (auto _ : state) {
    auto result = segmentFromSeeds(preparedPhantom(), defaultPhantom().seeds, SegmentationParams{});
    for (const StageTiming& t : result->timings)
      if (t.stage != "smoothing" && t.stage != "body mask") state.counters[t.stage + " s"] = t.seconds;
  }
  reportPeakMemory(state);
}

void automaticLabelling(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(segmentAutomatically(preparedPhantom(), SegmentationParams{}));
  reportPeakMemory(state);
}

// Everything from the CT: what `osteon segment` spends after reading its input.
void wholeSegmentationFromSeeds(benchmark::State& state) {
  for (auto _ : state) {
    auto prepared = prepareCt(defaultPhantom().ct, SegmentationParams{});
    benchmark::DoNotOptimize(segmentFromSeeds(*prepared, defaultPhantom().seeds, SegmentationParams{}));
  }
  reportPeakMemory(state);
}

// The same with the 3D method (segmentation.method: watershed), from one interior
// seed per bone as a user clicks them; alone, for its peak memory:
//   build/bench/segmentation_bench --benchmark_filter=3D
void wholeSegmentationWatershed(benchmark::State& state) {
  SegmentationParams params;
  params.method = SegmentationMethod::Watershed;
  for (auto _ : state) {
    auto prepared = prepareCt(defaultPhantom().ct, params);
    benchmark::DoNotOptimize(segmentFromSeeds(*prepared, defaultPhantom().interior_seeds, params));
  }
  reportPeakMemory(state);
}

void wholeSegmentationAutomatic(benchmark::State& state) {
  for (auto _ : state) {
    auto prepared = prepareCt(defaultPhantom().ct, SegmentationParams{});
    benchmark::DoNotOptimize(segmentAutomatically(*prepared, SegmentationParams{}));
  }
  reportPeakMemory(state);
}

BENCHMARK(smoothing)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(bodyMaskStage)->Name("body mask")->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(seedSearch)->Name("seed search")->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(seededLabelling)->Name("labelling from seeds")->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(automaticLabelling)->Name("labelling, automatic")->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(wholeSegmentationFromSeeds)
    ->Name("whole, from seeds")
    ->Unit(benchmark::kSecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(wholeSegmentationWatershed)
    ->Name("whole, from interior seeds, 3D method")
    ->Unit(benchmark::kSecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(wholeSegmentationAutomatic)->Name("whole, automatic")->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();

}  // namespace
}  // namespace osteon::segmentation

BENCHMARK_MAIN();
