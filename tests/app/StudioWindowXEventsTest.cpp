// osteon studio's window driven by real X events (xdotool, on an X server of the
// test's own), as a user drives it: a click validates a seed, a drag paints, Ctrl+Z
// undoes the stroke, Ctrl+S saves, M builds the models and opens the handling view
// (whose Esc comes back), V the stereo seed view (the desktop stylus places a seed
// there; Esc comes back), Esc quits. What each did is read back from
// the session file the window saves after every action.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <regex>
#include <thread>

#include "CliRunner.h"
#include "RenderTestSupport.h"
#include "StudioPanels.h"
#include "StudioScene.h"
#include "StudioUi.h"
#include "XWindowDriver.h"
#include "formats/MarkupsJson.h"
#include "io/VolumeIO.h"
#include "studio/StudioSession.h"
#include "support/TempDir.h"

namespace osteon::app {
namespace {

using formats::StudioActionKind;
using studio_app::StudioPane;
constexpr int kWidth = 1600, kHeight = 1000;  // the studio window's default size

// The kinds of the actions the session file has logged so far (none while it is unwritten).
std::vector<StudioActionKind> loggedKinds(const std::filesystem::path& session) {
  std::vector<StudioActionKind> kinds;
  auto file = formats::readStudioSession(session);
  if (file)
    for (const auto& a : file->log) kinds.push_back(a.kind);
  return kinds;
}

// Each test runs its own X server (xdotool's events reach only its windows) in a
// folder of its own; without xdotool or Xvfb it skips, or fails under CI.
class StudioWindowXEvents : public ::testing::Test {
 protected:
  void SetUp() override { OSTEON_REQUIRE_X_TOOLS(); }
  test::TempDir dir;
  const std::string d = dir.path().string();
};

// The candidates the window will find, found here too (the search is
// deterministic): the first one of the first axial slice the window shows, and
// where the window draws a point of that slice (xdotool's "x y", rows from the top).
struct FirstCandidate {
  bool found = false;
  Vec3 seed{0, 0, 0};
  std::optional<studio_app::StudioView> view;  // as the window's starts
  std::function<std::string(const Vec3&)> pixelOf;
};
FirstCandidate firstAxialCandidate(const std::filesystem::path& dir) {
  auto ct = io::readCtVolume(dir / "knee.nrrd");
  EXPECT_TRUE(ct) << ct.error().message;
  if (!ct) return {};
  auto opened = studio::StudioSession::open(ct->volume, segmentation::SegmentationParams{});
  EXPECT_TRUE(opened);
  if (!opened) return {};
  studio::StudioSession& session = **opened;
  EXPECT_TRUE(session.perform(formats::makeAction(StudioActionKind::FindSeeds)));
  const VolumeGeometry g = session.ct().smoothed.geometry;
  FirstCandidate out;
  out.view.emplace(g);
  const int64_t k = osgkit::sliceThrough(g, osgkit::SliceAxis::Axial, out.view->crosshair()).index;
  const auto candidates = session.seeds().inSlice(k, SeedState::Candidate);
  if (candidates.empty()) return out;
  out.found = true;
  out.seed = session.seeds().seed(candidates.front())->seed.lps_mm;
  auto scene = std::make_shared<studio_app::StudioScene>(g);
  scene->layout(
      {0, studio_app::kStatusHeightPx, kWidth - studio_app::kPanelWidthPx, kHeight - studio_app::kStatusHeightPx});
  scene->showSlices(*out.view, session);
  out.pixelOf = [scene, g](const Vec3& lps) {
    const auto [w, h] = osgkit::sliceSize(g, osgkit::SliceAxis::Axial);
    const auto [column, row] = osgkit::pixelOfVoxel(g, osgkit::SliceAxis::Axial, nearestVoxel(g, lps));
    const auto [x, y] = scene->windowPixelOf(StudioPane::Axial, (column + 0.5) / static_cast<double>(w),
                                             (row + 0.5) / static_cast<double>(h));
    return std::to_string(static_cast<int>(x)) + " " + std::to_string(static_cast<int>(kHeight - 1 - y));
  };
  return out;
}

// What the window saved at the end: the view as it was left (the crosshair where it
// started, the bone window), and the seed clicked as the one accepted, in its first bone.
void checkWhatWasSaved(const std::filesystem::path& session_file, const std::filesystem::path& seeds_file,
                       const Vec3& seed, const Vec3& crosshair) {
  auto left = formats::readStudioSession(session_file);
  ASSERT_TRUE(left) << left.error().message;
  ASSERT_TRUE(left->view) << "the session file keeps no view";
  EXPECT_LT(norm(left->view->crosshair_lps_mm - crosshair), 1e-6);
  EXPECT_EQ(left->view->window, osgkit::kBoneWindow.window);
  auto seeds = formats::readSeeds(seeds_file);
  ASSERT_TRUE(seeds) << seeds.error().message;
  int accepted = 0;
  for (const auto& list : *seeds)
    for (size_t n = 0; n < list.points_lps_mm.size(); ++n)
      if (list.name == "bone-1") {
        ++accepted;
        EXPECT_LT(norm(list.points_lps_mm[n] - seed), 1e-3);
      }
  EXPECT_EQ(accepted, 1);
}

// V opens the stereo seed view; with --tracker desktop the mouse is the stylus,
// its tip on the screen-facing plane through the volume's centre, where the three
// slice planes cross. Holding G (the big button) places a seed at the tip, Ctrl+Z
// takes it back, Esc comes back to the studio.
void placeAStylusSeed(const std::function<bool(const std::string&)>& xdotool,
                      const std::function<std::string(const std::string&, const std::filesystem::path&)>& takeKeyboard,
                      const std::function<std::string()>& studioSaid, const std::filesystem::path& session_file,
                      const Vec3& crosshair) {
  const std::filesystem::path seeds_file = session_file.parent_path() / "knee.mrk.json";
  const size_t before_stylus = loggedKinds(session_file).size();
  ASSERT_TRUE(xdotool("key v"));
  const std::string stereo = takeKeyboard("Osteon: monitor", seeds_file);
  ASSERT_FALSE(stereo.empty()) << "no stereo seed view";
  ASSERT_TRUE(xdotool("mousemove --window " + stereo + " 640 400"));  // the screen's centre: the volume's
  ASSERT_TRUE(xdotool("keydown g"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == before_stylus + 1; }))
      << "the stylus placed no seed" << studioSaid();
  ASSERT_TRUE(xdotool("keyup g"));
  EXPECT_EQ(loggedKinds(session_file)[before_stylus], StudioActionKind::AddSeed);
  if (auto placed = formats::readStudioSession(session_file); placed && placed->log.size() > before_stylus) {
    EXPECT_LT(norm(placed->log[before_stylus].at_lps_mm - crosshair), 2.0) << "not where the planes cross";
  }
  ASSERT_TRUE(xdotool("key ctrl+z"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == before_stylus + 2; }))
      << "Ctrl+Z in the stereo seed view: nothing logged" << studioSaid();
  EXPECT_EQ(loggedKinds(session_file)[before_stylus + 1], StudioActionKind::Undo);
  ASSERT_TRUE(xdotool("key Escape"));
  ASSERT_FALSE(takeKeyboard("Osteon studio", seeds_file).empty()) << "the studio did not come back";
  EXPECT_NE(studioSaid().find("studio: back from the stereo seed view"), std::string::npos) << studioSaid();
}

TEST_F(StudioWindowXEvents,
       AClickValidatesASeedADragPaintsCtrlZUndoesItCtrlSSavesMHandlesTheModelsVPlacesAStylusSeedEscQuits) {
  const test::PrivateXServer xserver(dir.path(), kWidth, kHeight);
  ASSERT_FALSE(xserver.display().empty()) << "Xvfb did not start";
  auto xdotool = [&xserver](const std::string& arguments) {
    return std::system(xserver.on("xdotool " + arguments).c_str()) == 0;
  };
  ASSERT_EQ(test::osteon("phantom -q --size 180,180,106 -o " + d).exit_code, 0);

  const FirstCandidate first = firstAxialCandidate(dir.path());
  ASSERT_TRUE(first.found) << "no candidate in the first axial slice shown";
  const Vec3& seed = first.seed;
  const auto& pixelOf = first.pixelOf;
  const studio_app::StudioView& view = *first.view;

  const std::filesystem::path session_file = dir / "knee.session.json";
  const test::WindowProcess studio(
      xserver, std::string(OSTEON_EXECUTABLE) + " studio " + d + "/knee.nrrd --tracker desktop", dir.path());
  auto studioSaid = [&] { return studio.printed(); };
  auto takeKeyboard = [&](const std::string& name, const std::filesystem::path& ctrl_s_writes) {
    return test::takeKeyboard(xserver, name, ctrl_s_writes, studio);
  };
  const std::filesystem::path seeds_file = dir / "knee.mrk.json";
  const std::string window = takeKeyboard("Osteon studio", seeds_file);
  ASSERT_FALSE(window.empty());
  ASSERT_TRUE(loggedKinds(session_file).empty());

  ASSERT_TRUE(xdotool("key f"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == 1; }))
      << "find seeds: nothing logged" << studioSaid();

  ASSERT_TRUE(xdotool("mousemove --window " + window + " " + pixelOf(seed) + " click 1"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == 2; }))
      << "the click: nothing logged" << studioSaid();
  EXPECT_EQ(loggedKinds(session_file)[1], StudioActionKind::AcceptNear);

  const Vec3 centre = view.crosshair();
  ASSERT_TRUE(xdotool("key p"));
  ASSERT_TRUE(xdotool("mousemove --window " + window + " " + pixelOf(centre + Vec3{-8, 0, 0}) + " mousedown 1"));
  for (double x : {-4.0, 0.0, 4.0, 8.0})
    ASSERT_TRUE(xdotool("mousemove --window " + window + " " + pixelOf(centre + Vec3{x, 0, 0})));
  ASSERT_TRUE(xdotool("mouseup 1"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == 4; }))
      << "the drag: nothing logged" << studioSaid();
  EXPECT_EQ(loggedKinds(session_file)[2], StudioActionKind::AddBone);  // the bone's first paint makes it
  EXPECT_EQ(loggedKinds(session_file)[3], StudioActionKind::Paint);

  ASSERT_TRUE(xdotool("key ctrl+z"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == 5; }))
      << "Ctrl+Z: nothing logged" << studioSaid();
  EXPECT_EQ(loggedKinds(session_file)[4], StudioActionKind::Undo);

  ASSERT_TRUE(xdotool("key ctrl+s"));
  ASSERT_TRUE(test::waitFor([&] { return std::filesystem::exists(seeds_file); }))
      << "Ctrl+S saved no seeds" << studioSaid();

  // Ctrl+Y paints again; M builds the models and hands them to the handling view
  // (osteon view's window, whose Ctrl+S saves the bones' poses); its Esc comes back.
  ASSERT_TRUE(xdotool("key ctrl+y"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == 6; }))
      << "Ctrl+Y: nothing logged" << studioSaid();
  // G segments the accepted seed's bone, K then measures its confidence (both on the worker).
  ASSERT_TRUE(xdotool("key g"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == 7; }))
      << "G: nothing logged" << studioSaid();
  EXPECT_EQ(loggedKinds(session_file)[6], StudioActionKind::Segment);
  ASSERT_TRUE(xdotool("key k"));
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == 8; }))
      << "K: nothing logged" << studioSaid();
  EXPECT_EQ(loggedKinds(session_file)[7], StudioActionKind::Confidence);
  ASSERT_TRUE(xdotool("key m"));
  ASSERT_FALSE(takeKeyboard("Osteon: monitor", dir / "knee.scene.json").empty());
  ASSERT_TRUE(xdotool("key Escape"));
  ASSERT_FALSE(takeKeyboard("Osteon studio", seeds_file).empty()) << "the studio did not come back";
  EXPECT_NE(studioSaid().find("build models: 1 bones, "), std::string::npos) << studioSaid();
  EXPECT_NE(studioSaid().find("studio: back from the handling view"), std::string::npos);

  ASSERT_NO_FATAL_FAILURE(placeAStylusSeed(xdotool, takeKeyboard, studioSaid, session_file, view.crosshair()));
  ASSERT_TRUE(xdotool("key ctrl+s"));  // the seeds once more, for the checks below
  ASSERT_TRUE(test::waitFor([&] { return std::filesystem::exists(seeds_file); }))
      << "Ctrl+S saved no seeds" << studioSaid();
  ASSERT_TRUE(xdotool("key Escape"));
  ASSERT_TRUE(test::waitFor([&] { return std::filesystem::exists(dir / "exit.txt"); }))
      << "Esc did not quit" << studioSaid();
  std::string exit_code;
  std::ifstream(dir / "exit.txt") >> exit_code;
  EXPECT_EQ(exit_code, "0");
  checkWhatWasSaved(session_file, seeds_file, seed, view.crosshair());
}

// A double click as X delivers it (xdotool: two clicks 60 ms apart) on a candidate
// accepts it with the candidates connected to it: the paper's chain-accept.
TEST_F(StudioWindowXEvents, ARealDoubleClickAcceptsTheChain) {
  const test::PrivateXServer xserver(dir.path(), kWidth, kHeight);
  ASSERT_FALSE(xserver.display().empty()) << "Xvfb did not start";
  ASSERT_EQ(test::osteon("phantom -q --size 180,180,106 -o " + d).exit_code, 0);
  const FirstCandidate first = firstAxialCandidate(dir.path());
  ASSERT_TRUE(first.found) << "no candidate in the first axial slice shown";
  const std::filesystem::path session_file = dir / "knee.session.json";
  const test::WindowProcess studio(xserver, std::string(OSTEON_EXECUTABLE) + " studio " + d + "/knee.nrrd", dir.path());
  const std::string window = test::takeKeyboard(xserver, "Osteon studio", dir / "knee.mrk.json", studio);
  ASSERT_FALSE(window.empty());
  ASSERT_EQ(std::system(xserver.on("xdotool key f").c_str()), 0);
  ASSERT_TRUE(test::waitFor([&] { return loggedKinds(session_file).size() == 1; })) << studio.printed();
  ASSERT_EQ(std::system(xserver
                            .on("xdotool mousemove --window " + window + " " + first.pixelOf(first.seed) +
                                " click --repeat 2 --delay 60 1")
                            .c_str()),
            0);
  ASSERT_TRUE(test::waitFor([&] {
    const auto kinds = loggedKinds(session_file);
    return std::find(kinds.begin(), kinds.end(), StudioActionKind::AcceptGroup) != kinds.end();
  })) << "the double click accepted no chain"
      << studio.printed();
  const auto kinds = loggedKinds(session_file);
  ASSERT_EQ(kinds.size(), 3u);
  EXPECT_EQ(kinds[1], StudioActionKind::AcceptNear);  // the first click, then the double click
  auto seeds = formats::readStudioSession(session_file);
  ASSERT_TRUE(seeds) << seeds.error().message;
  EXPECT_LT(norm(seeds->log[2].at_lps_mm - first.seed), 1e-3);
  EXPECT_EQ(std::system(xserver.on("xdotool key Escape").c_str()), 0);
  EXPECT_TRUE(test::waitFor([&] { return std::filesystem::exists(dir / "exit.txt"); })) << studio.printed();
}

// On a screen smaller than the studio's 1600 x 1000 window, the window opens fitted to
// it (its status line stays on the screen), and still takes keys.
TEST_F(StudioWindowXEvents, OnASmallScreenTheWindowFitsIt) {
  const test::PrivateXServer xserver(dir.path(), 1280, 800);
  ASSERT_FALSE(xserver.display().empty()) << "Xvfb did not start";
  ASSERT_EQ(test::osteon("phantom -q --size 64,64,40 -o " + d).exit_code, 0);
  const test::WindowProcess studio(xserver, std::string(OSTEON_EXECUTABLE) + " studio " + d + "/knee.nrrd", dir.path());
  const std::string window = test::takeKeyboard(xserver, "Osteon studio", dir / "knee.mrk.json", studio);
  ASSERT_FALSE(window.empty());
  const test::CommandResult geometry = test::run(xserver.on("xdotool getwindowgeometry " + window));
  std::smatch size;
  ASSERT_TRUE(std::regex_search(geometry.output, size, std::regex("Geometry: (\\d+)x(\\d+)"))) << geometry.output;
  EXPECT_LE(std::stoi(size[1]), 1280) << geometry.output;
  EXPECT_LE(std::stoi(size[2]), 800) << geometry.output;
  EXPECT_GT(std::stoi(size[2]), 600) << geometry.output;  // fitted, not shrunk to nothing
  EXPECT_EQ(std::system(xserver.on("xdotool key Escape").c_str()), 0);
  EXPECT_TRUE(test::waitFor([&] { return std::filesystem::exists(dir / "exit.txt"); })) << studio.printed();
}

// Where the window's panel puts a widget (StudioPanels::drawnAt): the panels built
// in this process as the window builds them on a new session of the same CT, in a
// window of the same size, and laid out (not drawn); its centre as "X Y".
std::string panelWidgetCentre(const std::filesystem::path& dir, const std::string& id) {
  auto ct = io::readCtVolume(dir / "knee.nrrd");
  EXPECT_TRUE(ct) << ct.error().message;
  if (!ct) return "";
  auto opened = studio::StudioSession::open(ct->volume, segmentation::SegmentationParams{});
  if (!opened) return "";
  const VolumeGeometry g = (*opened)->ct().smoothed.geometry;
  studio_app::StudioView view(g);
  studio_app::StudioController controller(**opened, view, studio_app::studioFilesBeside(dir / "knee.nrrd"));
  controller.showAllAgain();
  studio_app::StudioScene scene(g);
  studio_app::StudioUi ui(controller, scene);
  for (int frame = 0; frame < 3; ++frame) ui.imgui->layOut(kWidth, kHeight);  // windows settle their size
  const auto rect = ui.panels->drawnAt(id);
  EXPECT_TRUE(rect) << id << " was not drawn";
  if (!rect) return "";
  return std::to_string(static_cast<int>((rect->x0 + rect->x1) / 2)) + " " +
         std::to_string(static_cast<int>((rect->y0 + rect->y1) / 2));
}

// Clicks of 20 ms on the panel, a press and its release within one frame (ImGui 1.86
// saw neither; ImGuiLayer gives each its own frame): one on the new bone's name
// field, the name typed, one on New bone; a Ctrl+click on the slice then adds a seed
// to that bone, as the session's log shows.
TEST_F(StudioWindowXEvents, TwentyMillisecondClicksOnTheNameFieldAndNewBoneMakeTheBone) {
  const test::PrivateXServer xserver(dir.path(), kWidth, kHeight);
  ASSERT_FALSE(xserver.display().empty()) << "Xvfb did not start";
  ASSERT_EQ(test::osteon("phantom -q --size 180,180,106 -o " + d).exit_code, 0);
  const FirstCandidate first = firstAxialCandidate(dir.path());
  ASSERT_TRUE(first.found) << "no candidate in the first axial slice shown";
  const std::string field = panelWidgetCentre(dir.path(), "##newbone"),
                    new_bone = panelWidgetCentre(dir.path(), "New bone");
  ASSERT_FALSE(field.empty() || new_bone.empty());

  const std::filesystem::path session_file = dir / "knee.session.json";
  const test::WindowProcess studio(xserver, std::string(OSTEON_EXECUTABLE) + " studio " + d + "/knee.nrrd", dir.path());
  const std::string window = test::takeKeyboard(xserver, "Osteon studio", dir / "knee.mrk.json", studio);
  ASSERT_FALSE(window.empty());
  auto xdotool = [&xserver](const std::string& arguments) {
    return std::system(xserver.on("xdotool " + arguments).c_str()) == 0;
  };
  auto shortClick = [&](const std::string& at) {
    return xdotool("mousemove --window " + window + " " + at + " mousedown 1 sleep 0.02 mouseup 1");
  };
  ASSERT_TRUE(shortClick(field));
  ASSERT_TRUE(xdotool("type --delay 30 ulna"));
  ASSERT_TRUE(shortClick(new_bone));
  ASSERT_TRUE(
      xdotool("mousemove --window " + window + " " + first.pixelOf(first.seed) + " keydown ctrl click 1 keyup ctrl"));
  ASSERT_TRUE(test::waitFor([&] {
    auto saved = formats::readStudioSession(session_file);
    if (!saved) return false;
    return std::any_of(saved->log.begin(), saved->log.end(), [](const formats::StudioAction& a) {
      return a.kind == StudioActionKind::AddSeed && a.bone == "ulna";
    });
  })) << "no seed added to 'ulna': the short clicks were lost (the field at "
      << field << ", New bone at " << new_bone << "; logged:" <<
      [&] {
        std::string logged;
        if (auto saved = formats::readStudioSession(session_file))
          for (const formats::StudioAction& a : saved->log)
            logged += std::string(" ") + formats::actionName(a.kind) + " '" + a.bone + "'";
        return logged;
      }()
      << ")" << studio.printed();
  EXPECT_EQ(std::system(xserver.on("xdotool key Escape").c_str()), 0);
  EXPECT_TRUE(test::waitFor([&] { return std::filesystem::exists(dir / "exit.txt"); })) << studio.printed();
}

// A CT in a folder the user cannot write (run as `nobody` when the test is root, who
// could write anywhere): the window says so on opening and keeps the work in the
// user's data folder — Ctrl+S writes the seeds and the session there — and writes
// nothing beside the CT.
TEST_F(StudioWindowXEvents, ACtInAReadOnlyFolderKeepsItsWorkInTheUsersDataFolder) {
  const test::PrivateXServer xserver(dir.path(), 1280, 800);
  ASSERT_FALSE(xserver.display().empty()) << "Xvfb did not start";
  const std::filesystem::path ct = dir / "scans", data = dir / "data";
  ASSERT_EQ(test::osteon("phantom -q --size 64,64,40 -o " + ct.string()).exit_code, 0);
  const auto files_before = std::distance(std::filesystem::directory_iterator(ct), {});
  const test::WindowProcess studio(
      xserver, test::asUserWhoCannotWrite(ct, data) + OSTEON_EXECUTABLE + " studio " + (ct / "knee.nrrd").string(),
      dir.path());
  const std::filesystem::path mine = test::userDataFolderMade(data);  // made as the window opens
  ASSERT_FALSE(mine.empty()) << "no folder in the user's data folder" << studio.printed();
  const std::string window = test::takeKeyboard(xserver, "Osteon studio", mine / "knee.mrk.json", studio);
  ASSERT_FALSE(window.empty());
  EXPECT_TRUE(std::filesystem::exists(mine / "knee.session.json")) << studio.printed();
  EXPECT_NE(
      studio.printed().find(ct.string() + " is read-only: the session, labels and seeds are saved in " + mine.string()),
      std::string::npos)
      << studio.printed();
  EXPECT_NE(studio.printed().find("the session is saved to " + (mine / "knee.session.json").string()),
            std::string::npos)
      << studio.printed();
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(ct), {}), files_before)
      << "something was written beside the CT";
  EXPECT_EQ(std::system(xserver.on("xdotool key Escape").c_str()), 0);
  EXPECT_TRUE(test::waitFor([&] { return std::filesystem::exists(dir / "exit.txt"); })) << studio.printed();
  test::restoreWrite(ct);
}

}  // namespace
}  // namespace osteon::app
