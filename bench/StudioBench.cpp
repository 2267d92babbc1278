// The studio's session with 500 seeds and 30 bones on the default knee phantom
// (512×512×156): how long the actions a user repeats take (accept seeds near a
// click, discard, undo, redo, a brush stroke, saving the seeds) and drawing a
// slice view with every seed and bone, so that the window can stay responsive; and
// the time from an edit of one bone's seeds to its updated overlay.
// Run:
//   build/bench/studio_bench

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "StudioView.h"
#include "phantom/KneePhantom.h"
#include "studio/StudioSession.h"

namespace osteon::studio {
namespace {

using formats::StudioAction;
using Kind = formats::StudioActionKind;

StudioAction act(Kind kind, Vec3 at = {0, 0, 0}, double radius_mm = 0, std::string bone = "") {
  return formats::makeAction(kind, at, radius_mm, std::move(bone));
}

double millisecondsOf(const std::function<void()>& work) {
  const auto t0 = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The default knee phantom and a studio session on it; none, the benchmark
// skipped with the reason, when either cannot be made.
struct PhantomSession {
  phantom::KneePhantom knee;
  std::unique_ptr<StudioSession> session;
};
std::optional<PhantomSession> openPhantomSession(benchmark::State& state) {
  auto knee = phantom::makeKneePhantom(phantom::PhantomParams{});
  if (!knee) {
    state.SkipWithError(knee.error().message.c_str());
    return std::nullopt;
  }
  auto opened = StudioSession::open(knee->ct, segmentation::SegmentationParams{});
  if (!opened) {
    state.SkipWithError(opened.error().message.c_str());
    return std::nullopt;
  }
  return PhantomSession{std::move(*knee), std::move(*opened)};
}

void fiveHundredSeedsThirtyBones(benchmark::State& state) {
  auto made = openPhantomSession(state);
  if (!made) return;
  const phantom::KneePhantom* knee = &made->knee;
  StudioSession& session = *made->session;
  (void)session.perform(act(Kind::FindSeeds));
  // 30 bones, each with a brush stroke of labels, and user seeds up to 500 in all,
  // spread over the knee's bones (their truth voxels, every n-th).
  std::vector<Vec3> bone_points;
  const LabelImage& truth = knee->truth.image;
  for (size_t v = 0; v < truth.voxels.size(); v += 4099)
    if (truth.voxels[v]) {
      const Index3 i = truth.geometry.indexOf(static_cast<int64_t>(v));
      bone_points.push_back(truth.geometry.indexToLps({double(i[0]), double(i[1]), double(i[2])}));
    }
  for (int b = 0; b < 30; ++b) {
    const std::string bone = "bone-" + std::to_string(b + 1);
    (void)session.perform(act(Kind::AddBone, {}, 0, bone));
    (void)session.perform(act(Kind::Paint, bone_points[static_cast<size_t>(b * 7) % bone_points.size()], 4, bone));
  }
  for (size_t n = 0; session.seeds().ids().size() < 500; ++n)
    (void)session.perform(
        act(Kind::AddSeed, bone_points[(n * 13) % bone_points.size()], 0, "bone-" + std::to_string(n % 30 + 1)));
  studio_app::StudioView view(knee->ct.geometry);

  for (auto _ : state) {
    std::vector<double> accept, discard, undo, redo, stroke, render;
    for (int n = 0; n < 20; ++n) {
      const Vec3 at = bone_points[static_cast<size_t>(n * 31) % bone_points.size()];
      accept.push_back(millisecondsOf([&] { (void)session.perform(act(Kind::AcceptNear, at, 30, "bone-1")); }));
      discard.push_back(millisecondsOf([&] { (void)session.perform(act(Kind::DiscardNear, at, 5)); }));
      undo.push_back(millisecondsOf([&] { (void)session.perform(act(Kind::Undo)); }));
      redo.push_back(millisecondsOf([&] { (void)session.perform(act(Kind::Redo)); }));
      stroke.push_back(millisecondsOf([&] { (void)session.perform(act(Kind::Paint, at, 3, "bone-2")); }));
      render.push_back(
          millisecondsOf([&] { benchmark::DoNotOptimize(view.render(osgkit::SliceAxis::Axial, session)); }));
    }
    StudioAction save = act(Kind::SaveSeeds);
    save.path = std::filesystem::temp_directory_path() / "osteon-studio-bench.mrk.json";
    state.counters["save_seeds_ms"] = millisecondsOf([&] { (void)session.perform(save); });
    std::filesystem::remove(save.path);
    state.counters["seeds"] = static_cast<double>(session.seeds().ids().size());
    state.counters["bones"] = static_cast<double>(session.labels().table.labels.size());
    state.counters["accept_near_ms"] = median(accept);
    state.counters["discard_near_ms"] = median(discard);
    state.counters["undo_ms"] = median(undo);
    state.counters["redo_ms"] = median(redo);
    state.counters["brush_ms"] = median(stroke);
    state.counters["axial_view_ms"] = median(render);
  }
}
BENCHMARK(fiveHundredSeedsThirtyBones)->Unit(benchmark::kMillisecond)->Iterations(1);

// From an edit of one bone's seeds to the updated overlay: a seed added to the
// fibula, segment (that bone alone: the others as they are), the axial view drawn
// again through it; beside it the whole pipeline (segment with "full") for the
// same edit. Five edits, medians.
void oneBonesSeedsChangedToTheOverlay(benchmark::State& state) {
  auto made = openPhantomSession(state);
  if (!made) return;
  const phantom::KneePhantom* knee = &made->knee;
  StudioSession& session = *made->session;
  for (const StudioAction& a : {act(Kind::FindSeeds), act(Kind::AcceptNear, {-7.4, -11.6, 20.8}, 20, "femur"),
                                act(Kind::AcceptNear, {-2.5, -14.9, -25.8}, 30, "tibia"),
                                act(Kind::AcceptNear, {-32.9, 24.3, -45}, 10, "fibula"),
                                act(Kind::AcceptNear, {-2.8, -34.4, 19.3}, 15, "patella"), act(Kind::Segment)})
    if (auto said = session.perform(a); !said) {
      state.SkipWithError(said.error().message.c_str());
      return;
    }
  const Vec3 fibula = knee->interior_seeds[2].points_lps_mm[0];
  studio_app::StudioView view(knee->ct.geometry);
  view.setCrosshair(fibula);
  StudioAction full = act(Kind::Segment);
  full.full = true;
  for (auto _ : state) {
    std::vector<double> alone, whole;
    for (int n = 0; n < 5; ++n) {
      const Vec3 at = fibula + Vec3{0, 0, 3.0 * n};
      (void)session.perform(full);  // the labels as a segmentation left them
      (void)session.perform(act(Kind::AddSeed, at, 0, "fibula"));
      alone.push_back(millisecondsOf([&] {
        (void)session.perform(act(Kind::Segment));
        benchmark::DoNotOptimize(view.render(osgkit::SliceAxis::Axial, session));
      }));
      (void)session.perform(act(Kind::Undo));  // the fibula's segment
      whole.push_back(millisecondsOf([&] {
        (void)session.perform(full);
        benchmark::DoNotOptimize(view.render(osgkit::SliceAxis::Axial, session));
      }));
    }
    state.counters["one_bone_to_overlay_ms"] = median(alone);
    state.counters["full_pipeline_to_overlay_ms"] = median(whole);
  }
}
BENCHMARK(oneBonesSeedsChangedToTheOverlay)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace osteon::studio

BENCHMARK_MAIN();
