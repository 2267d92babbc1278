#pragma once
// Runs the viewer over loaded bones, interactively in a window. Its screenshots
// (osteon view --screenshot) are scene script runs (app/scene).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <osg/BoundingBox>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include "common/Expected.h"
#include "common/TriangleMesh.h"
#include "device/DesktopTracker.h"
#include "editing/BoneEditor.h"
#include "osgkit/DisplayWindows.h"
#include "osgkit/HeadTrackedDisplay.h"
#include "osgkit/Hud.h"
#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::viewer {

class BoneInteraction;

enum class ViewDirection { Anterior, Posterior, Left, Right, Superior, Inferior };
Expected<ViewDirection> parseViewDirection(const std::string& name);
// The direction the camera looks in, and its up, for a view turned `turn_deg` about the head–foot axis.
std::pair<osg::Vec3d, osg::Vec3d> viewAxes(ViewDirection view, double turn_deg = 0);
// The sphere setHome frames so that `box`, seen from `view`, just fills a window of
// `aspect` (width / height): its centre, and the larger of the box's half-height and
// half-width over the aspect, across the view.
osg::BoundingSphere framingSphere(const osg::BoundingBox& box, ViewDirection view, double turn_deg, double aspect);
// The sphere that, framed by setHome's default distance, makes the box span `fill`
// (0–1) of the window's height or width, whichever it reaches first.
osg::BoundingSphere fillingSphere(const osg::BoundingBox& box, ViewDirection view, double turn_deg, double aspect,
                                  double fill);

// The home camera: from `view` (then turned `turn_deg` about the head–foot axis),
// the whole scene in sight, or its centre at `distance_mm` (a life-size display
// puts it on the screen plane).
void setHome(osgGA::TrackballManipulator& manipulator, const osg::BoundingSphere& bounds, ViewDirection view,
             std::optional<double> distance_mm, double turn_deg = 0);

// Where Ctrl+S saves when no --scene is given: beside the input, named as it is
// up to its first dot (knee-bones.seg.nrrd → knee-bones.scene.json; a folder
// meshes/ → meshes.scene.json).
std::filesystem::path defaultPlacementsFile(const std::filesystem::path& input);

// Where unsaved moves are kept when the window is closed without Esc:
// knee-bones.scene.json → knee-bones.autosave.scene.json beside it.
std::filesystem::path autosavePlacementsFile(const std::filesystem::path& placements_file);

struct ViewerOptions {
  std::filesystem::path placements_file;         // Ctrl+S / Ctrl+L
  bool load_placements = false;                  // at start; interactively a missing file is created by Ctrl+S
  std::optional<std::string> select;             // bone selected at start
  ViewDirection view = ViewDirection::Anterior;  // where the camera looks from
  bool show_help = true;
  std::optional<size_t> table_rows;  // most pairs in the overlay's table (0: all; unset: the overlay's default)
  // Screens, windows, stereo, eyes and tracker. Life size: each screen shows the
  // scene at its true size for the head's eyes; otherwise (mono, no tracker, no
  // display config) one window and a plain 30° perspective camera.
  device::DisplayConfig display = device::singleScreenDisplay(520, 325, 600, 64, 1280, 800);
  bool life_size = false;
  std::optional<double> tracker_time_s;  // poll the tracker at this time (screenshots of a timeline)
  std::string esc_does = "quit";         // what the help says Esc does: the studio's handling view goes back
  std::string notice;                    // said on the status line at start ("… is read-only: …")
  // Called after each frame (benches drive the bones through it); false ends the run.
  std::function<bool(editing::BoneEditor&)> after_frame;
};

// The viewer's help (the key rows') with what Esc does in this run.
std::string helpTextFor(const ViewerOptions& options);

// The display's windows over the bones' graph and the overlay, for the viewer and
// scene runs: the plain camera's perspective when not life size, the overlay on its
// screen (its help hidden where it does not fit), the root holding both (given to
// the viewer). Call before viewer.realize(); `info` gets the letterbox notes.
struct ViewerWindows {
  std::vector<osgkit::DisplayWindow> windows;
  osg::ref_ptr<osg::Group> root;
};
Expected<ViewerWindows> openViewerWindows(osgViewer::Viewer& viewer, osgkit::HeadTrackedDisplay& display,
                                          osgkit::InteractiveBoneGraph& graph, osgkit::Hud& hud, bool life_size,
                                          bool headless, const std::function<void(const std::string&)>& info);

// The display the viewer and scene runs show on: its tracker opened (polled at
// options.tracker_time_s when given), and whether the scene is life size (a
// display config, a tracker or stereo) or in a plain perspective window.
struct RunDisplay {
  osg::ref_ptr<osgkit::HeadTrackedDisplay> display;
  device::DesktopTracker* desktop = nullptr;  // the mouse as the stylus, if that is the tracker (display owns it)
  bool life_size = false;
  // Life size: the head-tracked trackball, its home the scene's distance in front
  // of the screen; else a plain trackball, its home far enough to see everything.
  osg::ref_ptr<osgGA::TrackballManipulator> makeManipulator() const;
  std::optional<double> homeDistance() const;
};
Expected<RunDisplay> openRunDisplay(const ViewerOptions& options);

// What both runs add after their own handlers: `interaction`'s mouse and keys, the
// tracked stylus (its presses offered to `interaction`), the desktop tracker's
// mouse, window resizing; then the windows realized.
Status realizeViewer(osgViewer::Viewer& viewer, const RunDisplay& shown, osgkit::InteractiveBoneGraph& graph,
                     editing::BoneEditor& editor, osgkit::Hud& hud, BoneInteraction& interaction, osg::Group& root);

// `info` receives lines for the user (timings, where unsaved moves were kept).
Status runViewer(const std::vector<TriangleMesh>& bones, const ViewerOptions& options,
                 const std::function<void(const std::string&)>& info);

}  // namespace osteon::viewer
