#pragma once
// The physical display the viewer drives: a screen of known size, a viewer's head
// (fixed, or tracked by a device), and OSG's stereo modes. Each frame the centre
// eye's view and off-axis projection are set on the camera; in stereo, each eye
// gets its own from device::offAxisView (OSG's SceneView asks through
// StereoMatrices). Display space: the screen's centre at the origin, x right,
// y up, z towards the viewer, mm; the scene is placed by the trackball so that
// its centre lies on the screen plane, life size.

#include <memory>
#include <string>

#include <osg/Camera>
#include <osgGA/TrackballManipulator>
#include <osgUtil/SceneView>

#include "common/Expected.h"
#include "device/TrackerDevice.h"

namespace osteon::viewer {

enum class StereoMode { Mono, QuadBuffer, Anaglyph, SideBySide, TopBottom, RowInterleaved, ColumnInterleaved, Checkerboard };
Expected<StereoMode> parseStereoMode(const std::string& name);
const char* stereoModeNames();  // for --help

struct DisplayGeometry {
  double screen_width_mm = 520;      // the visible image, as measured on the screen
  double screen_height_mm = 325;
  double viewing_distance_mm = 600;  // the head's place when nothing tracks it: centred, this far away
  double interpupillary_mm = 64;
};

class HeadTrackedDisplay : public osg::Referenced {
 public:
  // `tracker` may be null: the head stays at the viewing position.
  HeadTrackedDisplay(const DisplayGeometry& geometry, std::unique_ptr<device::TrackerDevice> tracker);

  const DisplayGeometry& geometry() const { return geometry_; }
  // Polls the tracker at `time_s` and sets the camera for the centre eye, given the
  // trackball's view (world → the un-tracked eye at the viewing position).
  void updateCamera(osg::Camera& camera, const osg::Matrixd& trackball_view, double time_s);
  // Eye −1 (left) or +1 (right), after the last updateCamera.
  osg::Matrixd eyeView(int eye) const;
  osg::Matrixd eyeProjection(int eye) const;

  const device::DeviceState& deviceState() const { return state_; }
  bool tracked() const { return tracker_ != nullptr; }
  // "DTrack2 on UDP port 5000: connected, 120 packets, 2 dropped" (or LOST).
  std::string trackerStatus() const;
  // Display space (mm) → world (LPS mm), as of the last updateCamera.
  osg::Matrixd displayToWorld() const { return osg::Matrixd::inverse(world_to_display_); }
  const Vec3& headMm() const { return head_.translation_mm; }
  // Fixes the time the tracker is polled at (headless screenshots of a timeline).
  void pollAt(double time_s) { fixed_time_s_ = time_s; has_fixed_time_ = true; }

 private:
  Vec3 eye(int which) const;
  osg::Matrixd projectionFrom(const Vec3& eye) const;
  osg::Matrixd viewFrom(const Vec3& eye) const;

  DisplayGeometry geometry_;
  std::unique_ptr<device::TrackerDevice> tracker_;
  device::DeviceState state_;
  Pose head_;
  osg::Matrixd world_to_display_;
  double fixed_time_s_ = 0;
  bool has_fixed_time_ = false;
};

// The trackball, with the head-tracked display applied after it each frame.
class HeadTrackedManipulator : public osgGA::TrackballManipulator {
 public:
  explicit HeadTrackedManipulator(HeadTrackedDisplay& display) : display_(&display) {}
  void updateCamera(osg::Camera& camera) override;

 private:
  osg::ref_ptr<HeadTrackedDisplay> display_;
};

// Sets OSG's display settings for `mode` on the viewer's camera and hands each
// eye's matrices to its scene views. Call before realize(); quad-buffer and the
// interleaved modes also need their window traits (quadBufferStereo, stencil).
void configureStereo(osg::Camera& camera, StereoMode mode, HeadTrackedDisplay& display);

}  // namespace osteon::viewer
