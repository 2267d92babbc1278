#pragma once
// The physical display the viewer drives (device::DisplayConfig): screens of known
// place and size (one monitor or the walls of a CAVE), the viewer's head (fixed, or
// tracked by a device), and OSG's stereo modes. Each frame the tracker is polled
// once; every screen's camera then gets the centre eye's view and off-axis
// projection, and in stereo each eye gets its own (OSG's SceneView asks through
// StereoMatrices). The trackball places the scene: its eye is the un-tracked head,
// looking along display −z, with the scene's centre sceneDistance() in front.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <osg/Camera>
#include <osgGA/TrackballManipulator>

#include "device/DisplayConfig.h"
#include "device/HeadFollower.h"
#include "device/TrackerDevice.h"

namespace osteon::osgkit {

using device::StereoMode;

class HeadTrackedDisplay : public osg::Referenced {
 public:
  // `tracker` may be null: the head stays at config.head_mm. While the tracker is
  // lost or does not see the glasses, the head eases back to head_mm (HeadFollower).
  HeadTrackedDisplay(device::DisplayConfig config, std::unique_ptr<device::TrackerDevice> tracker);

  const device::DisplayConfig& config() const { return config_; }
  size_t screenCount() const { return config_.screens.size(); }
  // Reads the tracker at `time_s` (or the pollAt time): the head moves the eyes.
  // The device node calls it once per frame, before the cameras are placed.
  void poll(double time_s);
  // Places the scene by the trackball's view (world → the un-tracked head's eye
  // space), its centre `trackball_distance` in front of that eye.
  void place(const osg::Matrixd& trackball_view, double trackball_distance = 0);
  // A magnified scene (a knee that fills a CAVE): the trackball's centre stays the
  // centre, the scene around it `magnification` times its size, and that centre
  // put at `centre_mm` in display space (none: where the trackball puts it).
  // 1 and none: life size, the default.
  void setMagnification(double magnification, std::optional<osg::Vec3d> centre_mm);
  double magnification() const { return magnification_; }
  // The centre eye's view and projection of `screen`, as of the last poll and place.
  void applyTo(osg::Camera& camera, size_t screen) const;
  // Eye −1 (left), 0 (centre) or +1 (right).
  osg::Matrixd eyeView(size_t screen, int eye) const;
  osg::Matrixd eyeProjection(size_t screen, int eye) const;

  const device::DeviceState& deviceState() const { return state_; }
  bool tracked() const { return tracker_ != nullptr; }
  // "DTrack2 on UDP port 5000: connected, 120 packets, 2 dropped" (or LOST, or
  // "connected, no head body (glasses not seen)", or a refused head pose).
  std::string trackerStatus() const;
  // Display space (mm) → world (LPS mm), as of the last place.
  osg::Matrixd displayToWorld() const { return osg::Matrixd::inverse(world_to_display_); }
  const Vec3& headMm() const { return head_.head().translation_mm; }
  device::HeadSource headSource() const { return head_.source(); }
  // Fixes the time the tracker is polled at (headless screenshots of a timeline).
  void pollAt(double time_s) {
    fixed_time_s_ = time_s;
    has_fixed_time_ = true;
  }

 private:
  Vec3 eye(int which) const;

  device::DisplayConfig config_;
  std::unique_ptr<device::TrackerDevice> tracker_;
  device::DeviceState state_;
  device::HeadFollower head_;
  osg::Matrixd world_to_display_;
  std::vector<osg::Matrixd> screen_rotations_;  // display space → each screen's eye axes
  double far_mm_;
  double magnification_ = 1;
  std::optional<osg::Vec3d> magnified_centre_mm_;
  double fixed_time_s_ = 0;
  bool has_fixed_time_ = false;
};

// The trackball, with the head-tracked display placed after it each frame; the
// camera it drives shows the first screen.
class HeadTrackedManipulator : public osgGA::TrackballManipulator {
 public:
  explicit HeadTrackedManipulator(HeadTrackedDisplay& display) : display_(&display) {}
  void updateCamera(osg::Camera& camera) override;

 private:
  osg::ref_ptr<HeadTrackedDisplay> display_;
};

// Sets OSG's display settings for the config's stereo mode, once, before
// realize(); quad-buffer and the interleaved modes also need their window traits
// (quadBufferStereo, stencil).
void configureStereo(const device::DisplayConfig& config);
// Hands each eye's matrices for `screen` to the scene views of `camera`, which shows it.
void useTrackedEyes(osg::Camera& camera, HeadTrackedDisplay& display, size_t screen);

}  // namespace osteon::osgkit
