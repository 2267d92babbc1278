// The studio's label edits on the default knee phantom's truth labels
// (512×512×156): 200 brush strokes (5 mm spheres, alternately femur and tibia,
// walking through the knee) kept as undo steps. Reports the time per stroke, the
// memory the undo history holds, and the process's resident memory growth from
// the editor's start (goal: under 100 MB for the 200 steps). Run:
//   build/bench/labelling_bench

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>

#include "labelling/LabelEditor.h"
#include "phantom/KneePhantom.h"

namespace osteon::labelling {
namespace {

double residentMB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

void brushStrokesWithUndo(benchmark::State& state) {
  const auto phantom = phantom::makeKneePhantom(phantom::PhantomParams{});
  if (!phantom) {
    state.SkipWithError(phantom.error().message.c_str());
    return;
  }
  const Vec3 knee = phantom->interior_seeds[0].points_lps_mm.at(0);  // the femur's deepest point
  for (auto _ : state) {
    LabelEditor editor(phantom->truth);
    const double start_mb = residentMB();
    std::vector<double> ms;
    int64_t voxels = 0;
    for (int n = 0; n < 200; ++n) {
      // Down the femur towards the tibia and back, 1.5 mm a stroke, wandering sideways.
      const Vec3 centre = knee + Vec3{(n % 20 - 10) * 1.5, 0, -((n / 20) % 10) * 4.0};
      const auto t0 = std::chrono::steady_clock::now();
      auto stroke = editor.paint({centre, 5.0, BrushShape::Sphere}, n % 2 ? "femur" : "tibia");
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (!stroke) {
        state.SkipWithError(stroke.error().message.c_str());
        return;
      }
      voxels += stroke->voxels;
    }
    std::sort(ms.begin(), ms.end());
    state.counters["steps"] = static_cast<double>(editor.undoCount());
    state.counters["voxels_changed"] = static_cast<double>(voxels);
    state.counters["stroke_median_ms"] = ms[ms.size() / 2];
    state.counters["stroke_max_ms"] = ms.back();
    state.counters["history_MB"] = static_cast<double>(editor.historyBytes()) / (1024.0 * 1024.0);
    state.counters["rss_growth_MB"] = residentMB() - start_mb;
    const auto t0 = std::chrono::steady_clock::now();
    while (editor.undo()) {
    }
    state.counters["undo_all_ms"] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
}
BENCHMARK(brushStrokesWithUndo)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace osteon::labelling

BENCHMARK_MAIN();
