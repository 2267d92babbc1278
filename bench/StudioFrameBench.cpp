// The studio's window while its worker finds seeds and segments the default knee
// phantom (512×512×156): how long each frame's work takes (events, slice views,
// panels, drawing) and how far apart the frames come, median and worst, so that
// the window is seen to stay responsive. Then Build models, asked for as the
// segmentation ends: the window keeps drawing (and says so) while the bones are
// meshed on their own thread, and closes for the handling view with their meshes.
// Needs an X display. Run:
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/bench/studio_frame_bench

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "StudioWindow.h"
#include "common/Statistics.h"
#include "phantom/KneePhantom.h"
#include "studio/StudioSession.h"

namespace osteon::studio_app {
namespace {

using Kind = formats::StudioActionKind;
using Clock = std::chrono::steady_clock;

struct Phase {
  std::vector<double> work_ms, interval_ms;
  double seconds = 0;
};

int run() {
  std::printf("making the default knee phantom and preparing it (curvature flow)…\n");
  auto knee = phantom::makeKneePhantom(phantom::PhantomParams{});
  if (!knee) return std::fprintf(stderr, "phantom: %s\n", knee.error().message.c_str()), 1;
  auto opened = studio::StudioSession::open(knee->ct, segmentation::SegmentationParams{});
  if (!opened) return std::fprintf(stderr, "session: %s\n", opened.error().message.c_str()), 1;
  studio::StudioSession& session = **opened;
  StudioView view(session.ct().smoothed.geometry);

  // find seeds → accept one point per bone (the demo's studio script) and segment → Build models.
  const char* const kPhases[] = {"find seeds", "segment", "build models (meshing)"};
  std::map<std::string, Phase> phases;
  int phase = -1;
  Clock::time_point phase_start, last_frame = Clock::now();
  StudioWindowOptions options;
  options.after_frame = [&](StudioController& controller, double frame_ms) {
    const Clock::time_point now = Clock::now();
    const double interval = std::chrono::duration<double, std::milli>(now - last_frame).count();
    last_frame = now;
    if (phase >= 0) {
      Phase& p = phases[kPhases[phase]];
      p.work_ms.push_back(frame_ms);
      p.interval_ms.push_back(interval);
      p.seconds = std::chrono::duration<double>(now - phase_start).count();
    }
    if (controller.busy() || phase == 2) return true;  // Build models closes the window once its meshes are made
    phase_start = now;
    if (++phase == 2) controller.requestBuildModels();
    if (phase == 0) controller.request(formats::makeAction(Kind::FindSeeds));
    if (phase == 1) {
      controller.request(formats::makeAction(Kind::AcceptNear, {-7.4, -11.6, 20.8}, 20, "femur"));
      controller.request(formats::makeAction(Kind::AcceptNear, {-2.5, -14.9, -25.8}, 30, "tibia"));
      controller.request(formats::makeAction(Kind::AcceptNear, {-32.9, 24.3, -45}, 10, "fibula"));
      controller.request(formats::makeAction(Kind::AcceptNear, {-2.8, -34.4, 19.3}, 15, "patella"));
      controller.request(formats::makeAction(Kind::Segment));
    }
    return true;
  };
  std::vector<TriangleMesh> models;
  options.built_models = &models;
  StudioController controller(session, view, {});
  auto ended = runStudioWindow(controller, options);
  if (!ended) return std::fprintf(stderr, "window: %s\n", ended.error().message.c_str()), 1;
  std::printf("%-28s %8s %7s %22s %26s\n", "while", "seconds", "frames", "frame work ms (median, p95, max)",
              "frame interval ms (median, max)");
  for (const char* name : kPhases) {
    const Phase& p = phases[name];
    std::printf("%-28s %8.2f %7zu %10.1f %6.1f %6.1f %14.1f %8.1f\n", name, p.seconds, p.work_ms.size(),
                percentile(p.work_ms, 50), percentile(p.work_ms, 95), percentile(p.work_ms, 100),
                percentile(p.interval_ms, 50), percentile(p.interval_ms, 100));
  }
  std::printf("labels: %zu bones; Build models closed the window with %zu meshes\n",
              session.labels().table.labels.size(), models.size());
  const bool built = *ended == StudioWindowEnd::BuildModels && models.size() == 4;
  return session.labels().table.labels.size() == 4 && built ? 0 : 1;
}

}  // namespace
}  // namespace osteon::studio_app

int main() { return osteon::studio_app::run(); }
