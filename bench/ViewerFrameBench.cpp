// `osteon view`'s frames while the selected bone is dragged (1 mm a frame, 30 mm
// out and back, the help, the table and the proximity worker all live) against
// stock osgviewer's frames of the same bone files in a window of the same size:
// the intervals between frames, p50, p90 and p99, for the first 4, 16 and all of
// a folder's bones. With --still nothing moves (the proximity worker idles): the
// frames' drawing alone. osgviewer here is what `osgviewer a.osgb b.osgb …` runs: the
// files read into one group, a trackball, its default threading.
// Needs an X display and a folder of .osgb bones. Run:
//   build/app/osteon segment ../shared/data/ct-abdomen-pancreas-512x512x134 --auto -o /tmp/trunk.seg.nrrd
//   build/app/osteon mesh /tmp/trunk.seg.nrrd -o /tmp/trunk-bones --format osgb
//   xvfb-run -a -s "-screen 0 1280x1024x24" build/bench/viewer_frame_bench [--still] /tmp/trunk-bones

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <osgDB/ReadFile>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include "ViewerInput.h"
#include "ViewerRun.h"
#include "common/Statistics.h"

namespace osteon::viewer {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kWarmUpFrames = 30, kMeasuredFrames = 240;
constexpr double kDragReachMm = 30;

struct Quantiles {
  double p50 = 0, p90 = 0, p99 = 0;
};

Quantiles quantiles(const std::vector<double>& v) { return {percentile(v, 50), percentile(v, 90), percentile(v, 99)}; }

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

struct ViewerFrames {
  double first_frame_ms = 0;
  std::vector<double> intervals_ms;
};

// osteon view's own run (runViewer) on `bones`, bone 0 selected and dragged (unless still).
Expected<ViewerFrames> osteonFrames(const std::vector<TriangleMesh>& bones, const std::filesystem::path& scratch,
                                    bool still) {
  ViewerFrames frames;
  ViewerOptions options;
  options.select = bones.front().name;
  options.placements_file = scratch / "bench.scene.json";  // where unsaved moves would be kept
  const Clock::time_point start = Clock::now();
  Clock::time_point last = start;
  int frame = 0;
  options.after_frame = [&](editing::BoneEditor& editor) {
    const Clock::time_point now = Clock::now();
    if (frame == 0) frames.first_frame_ms = msSince(start);
    if (frame > kWarmUpFrames)
      frames.intervals_ms.push_back(std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
    if (frame == 0) editor.beginMove(0);
    const int step = frame % static_cast<int>(2 * kDragReachMm);
    Pose pose;
    pose.translation_mm = {step < kDragReachMm ? step : 2 * kDragReachMm - step, 0, 0};
    if (!still) editor.updateMove(pose);
    if (++frame <= kWarmUpFrames + kMeasuredFrames) return true;
    editor.cancelMove();
    return false;
  };
  // The run's own lines (the proximity hierarchies' build time) on stderr, timed from the start.
  auto info = [&](const std::string& line) { std::fprintf(stderr, "  %6.0f ms  %s\n", msSince(start), line.c_str()); };
  if (Status s = runViewer(bones, options, info); !s) return s.error();
  return frames;
}

// What osgviewer does with the same files: one group, a trackball, its defaults.
Expected<ViewerFrames> osgviewerFrames(const std::vector<std::filesystem::path>& files) {
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  for (const std::filesystem::path& f : files) {
    osg::ref_ptr<osg::Node> node = osgDB::readRefNodeFile(f.string());
    if (!node) return badInput(f.string() + ": osgDB could not read it");
    scene->addChild(node);
  }
  const Clock::time_point start = Clock::now();
  osgViewer::Viewer viewer;
  viewer.setUpViewInWindow(0, 0, 1280, 800);
  viewer.setSceneData(scene);
  viewer.setCameraManipulator(new osgGA::TrackballManipulator);
  viewer.realize();
  ViewerFrames frames;
  Clock::time_point last = start;
  for (int frame = 0; frame <= kWarmUpFrames + kMeasuredFrames && !viewer.done(); ++frame) {
    viewer.frame();
    const Clock::time_point now = Clock::now();
    if (frame == 0) frames.first_frame_ms = msSince(start);
    if (frame > kWarmUpFrames)
      frames.intervals_ms.push_back(std::chrono::duration<double, std::milli>(now - last).count());
    last = now;
  }
  return frames;
}

int run(const std::filesystem::path& folder, bool still) {
  std::vector<std::string> warnings;
  auto all = loadViewerBones(folder, mesh::BoneMeshParams{}, &warnings);  // mesh files: the parameters do not apply
  if (!all) return std::fprintf(stderr, "%s\n", all.error().message.c_str()), 1;
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() / "osteon-viewer-frame-bench";
  std::filesystem::create_directories(scratch);

  std::printf("%s: %zu bones; frame intervals in ms, bone 0 %s (osgviewer: the same files, still)\n",
              folder.string().c_str(), all->size(), still ? "selected, nothing moving" : "dragged");
  std::printf("%6s %10s | %28s | %28s | %12s\n", "bones", "triangles", "osteon view p50 p90 p99 (1st)",
              "osgviewer p50 p90 p99 (1st)", "ratio p50/p99");
  std::vector<size_t> counts = {4, 16, all->size()};
  counts.erase(std::remove_if(counts.begin(), counts.end(), [&](size_t n) { return n > all->size(); }), counts.end());
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  for (size_t n : counts) {
    const std::vector<TriangleMesh> bones(all->begin(), all->begin() + static_cast<std::ptrdiff_t>(n));
    std::vector<std::filesystem::path> files;
    size_t triangles = 0;
    for (const TriangleMesh& b : bones) {
      files.push_back(folder / (b.name + ".osgb"));
      triangles += b.triangleCount();
    }
    auto ours = osteonFrames(bones, scratch, still);
    if (!ours) return std::fprintf(stderr, "osteon view: %s\n", ours.error().message.c_str()), 1;
    auto peer = osgviewerFrames(files);
    if (!peer) return std::fprintf(stderr, "osgviewer: %s\n", peer.error().message.c_str()), 1;
    const Quantiles o = quantiles(ours->intervals_ms), p = quantiles(peer->intervals_ms);
    std::printf("%6zu %10zu | %6.1f %6.1f %6.1f (%5.0f) | %6.1f %6.1f %6.1f (%5.0f) | %5.2f %5.2f\n", n, triangles,
                o.p50, o.p90, o.p99, ours->first_frame_ms, p.p50, p.p90, p.p99, peer->first_frame_ms, o.p50 / p.p50,
                o.p99 / p.p99);
    std::fflush(stdout);
  }
  std::filesystem::remove_all(scratch);
  return 0;
}

}  // namespace
}  // namespace osteon::viewer

int main(int argc, char** argv) {
  const bool still = argc == 3 && std::string(argv[1]) == "--still";
  if (argc != 2 && !still) return std::fprintf(stderr, "usage: viewer_frame_bench [--still] FOLDER-OF-OSGB-BONES\n"), 2;
  return osteon::viewer::run(argv[still ? 2 : 1], still);
}
