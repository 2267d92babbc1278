#include "osgkit/HeadTrackedDisplay.h"

#include <algorithm>

#include <osg/DisplaySettings>
#include <osg/View>
#include <osgUtil/SceneView>
#include <osgViewer/Renderer>

#include "device/OffAxisProjection.h"
#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::osgkit {
namespace {

constexpr double kNearMm = 20;
constexpr double kFarFactor = 20;  // far plane at this many times the furthest screen or scene distance

struct StereoMatrices : osgUtil::SceneView::ComputeStereoMatricesCallback {
  StereoMatrices(HeadTrackedDisplay& d, size_t s) : display(&d), screen(s) {}
  osg::Matrixd computeLeftEyeProjection(const osg::Matrixd&) const override {
    return display->eyeProjection(screen, -1);
  }
  osg::Matrixd computeLeftEyeView(const osg::Matrixd&) const override { return display->eyeView(screen, -1); }
  osg::Matrixd computeRightEyeProjection(const osg::Matrixd&) const override {
    return display->eyeProjection(screen, 1);
  }
  osg::Matrixd computeRightEyeView(const osg::Matrixd&) const override { return display->eyeView(screen, 1); }
  osg::ref_ptr<HeadTrackedDisplay> display;
  size_t screen;
};

osg::DisplaySettings::StereoMode osgStereoMode(StereoMode mode) {
  switch (mode) {
    case StereoMode::QuadBuffer:
      return osg::DisplaySettings::QUAD_BUFFER;
    case StereoMode::SideBySide:
      return osg::DisplaySettings::HORIZONTAL_SPLIT;
    case StereoMode::TopBottom:
      return osg::DisplaySettings::VERTICAL_SPLIT;
    case StereoMode::RowInterleaved:
      return osg::DisplaySettings::HORIZONTAL_INTERLACE;
    case StereoMode::ColumnInterleaved:
      return osg::DisplaySettings::VERTICAL_INTERLACE;
    case StereoMode::Checkerboard:
      return osg::DisplaySettings::CHECKERBOARD;
    case StereoMode::Mono:
    case StereoMode::Anaglyph:
      break;
  }
  return osg::DisplaySettings::ANAGLYPHIC;
}

device::HeadFollowerParams headFollowing(const device::DisplayConfig& config) {
  device::HeadFollowerParams p;
  p.rest.translation_mm = config.head_mm;
  for (const device::ScreenConfig& s : config.screens) {
    p.screens.push_back(s.corners);
    p.screen_names.push_back(s.name);
  }
  return p;
}

}  // namespace

HeadTrackedDisplay::HeadTrackedDisplay(device::DisplayConfig config, std::unique_ptr<device::TrackerDevice> tracker)
    : config_(std::move(config)), tracker_(std::move(tracker)), head_(headFollowing(config_)) {
  double furthest = config_.sceneDistance();
  for (const device::ScreenConfig& s : config_.screens) {
    furthest = std::max(furthest, device::distanceToScreen(s.corners, config_.head_mm));
    // Eye space = r · (p − eye), r's rows the screen's right, up and normal: it
    // depends on the screen alone.
    const Mat3 r = device::offAxisView(s.corners, config_.head_mm, kNearMm, kNearMm * 2).rotation;
    screen_rotations_.push_back(toMatrix(Pose{r, {0, 0, 0}}));
  }
  far_mm_ = kFarFactor * furthest;
}

void HeadTrackedDisplay::poll(double time_s) {
  if (!tracker_) return;
  const double t = has_fixed_time_ ? fixed_time_s_ : time_s;
  state_ = tracker_->poll(t);
  // A head behind a screen (a glitch, a body swap, an uncalibrated tracker) would
  // turn its frustum inside out: the follower refuses it.
  head_.update(state_, t);
}

void HeadTrackedDisplay::place(const osg::Matrixd& trackball_view, double trackball_distance) {
  // The trackball's eye is the un-tracked head looking along −z: display = its eye
  // space moved to head_mm (row vectors: the translation comes last).
  const Vec3& h = config_.head_mm;
  const osg::Vec3d head(h[0], h[1], h[2]);
  if (magnification_ == 1 && !magnified_centre_mm_) {
    world_to_display_ = trackball_view * osg::Matrixd::translate(head);
    return;
  }
  // The trackball's centre is at (0, 0, −distance) in its eye space.
  const osg::Vec3d centre = magnified_centre_mm_.value_or(head + osg::Vec3d(0, 0, -trackball_distance));
  world_to_display_ = trackball_view * osg::Matrixd::translate(0, 0, trackball_distance) *
                      osg::Matrixd::scale(magnification_, magnification_, magnification_) *
                      osg::Matrixd::translate(centre);
}

void HeadTrackedDisplay::setMagnification(double magnification, std::optional<osg::Vec3d> centre_mm) {
  magnification_ = magnification;
  magnified_centre_mm_ = centre_mm;
  // The far plane must reach past the magnified scene.
  far_mm_ = std::max(far_mm_, kFarFactor * (centre_mm ? centre_mm->length() : 0.0));
}

void HeadTrackedDisplay::applyTo(osg::Camera& camera, size_t screen) const {
  camera.setViewMatrix(eyeView(screen, 0));
  camera.setProjectionMatrix(eyeProjection(screen, 0));
}

Vec3 HeadTrackedDisplay::eye(int which) const {
  const Pose& head = head_.head();
  if (which == 0) return head.translation_mm;
  const device::EyePair eyes = device::eyesOf(head.translation_mm, head.rotation, config_.interpupillary_mm);
  return which < 0 ? eyes.left_mm : eyes.right_mm;
}

osg::Matrixd HeadTrackedDisplay::eyeView(size_t screen, int which) const {
  const Vec3 e = eye(which);
  return world_to_display_ * osg::Matrixd::translate(-e[0], -e[1], -e[2]) * screen_rotations_[screen];
}

osg::Matrixd HeadTrackedDisplay::eyeProjection(size_t screen, int which) const {
  const device::Frustum f = device::offAxisView(config_.screens[screen].corners, eye(which), kNearMm, far_mm_).frustum;
  return osg::Matrixd::frustum(f.left, f.right, f.bottom, f.top, f.near_mm, f.far_mm);
}

std::string HeadTrackedDisplay::trackerStatus() const {
  if (!tracker_) return "";
  std::string line = tracker_->describe() + (state_.connected ? ": connected" : ": LOST (no data)");
  switch (head_.source()) {
    case device::HeadSource::NoHeadBody:
      line += ", no head body (glasses not seen)";
      break;
    case device::HeadSource::Refused:
      line += ", head pose refused (" + head_.lastRefusal() + "): check tracker_to_display";
      break;
    default:
      break;
  }
  if (state_.packets || state_.dropped)
    line += ", " + std::to_string(state_.packets) + " packets, " + std::to_string(state_.dropped) + " dropped";
  if (state_.bad_lines) line += ", " + std::to_string(state_.bad_lines) + " bad lines";
  return line;
}

void HeadTrackedManipulator::updateCamera(osg::Camera& camera) {
  display_->place(getInverseMatrix(), getDistance());
  display_->applyTo(camera, 0);
}

void configureStereo(const device::DisplayConfig& config) {
  // The process-wide settings, not a copy on the camera or view: a copy hides the
  // nested overlay camera (the text), even in mono. One viewer runs per process.
  osg::DisplaySettings* ds = osg::DisplaySettings::instance().get();
  ds->setStereo(config.stereo != StereoMode::Mono);
  ds->setStereoMode(osgStereoMode(config.stereo));
  // OSG's own stereo maths is replaced by StereoMatrices; these only keep its
  // fusion settings sane, from the first screen.
  const device::ScreenRect& first = config.screens.front().corners;
  ds->setEyeSeparation(static_cast<float>(config.interpupillary_mm));
  ds->setScreenWidth(static_cast<float>(norm(first.lower_right - first.lower_left)));
  ds->setScreenHeight(static_cast<float>(norm(first.upper_left - first.lower_left)));
  ds->setScreenDistance(static_cast<float>(device::distanceToScreen(first, config.head_mm)));
  ds->setUseSceneViewForStereoHint(true);
  ds->setSplitStereoAutoAdjustAspectRatio(false);
}

void useTrackedEyes(osg::Camera& camera, HeadTrackedDisplay& display, size_t screen) {
  if (auto* renderer = dynamic_cast<osgViewer::Renderer*>(camera.getRenderer()))
    for (unsigned i = 0; i < 2; ++i)
      if (osgUtil::SceneView* sv = renderer->getSceneView(i)) {
        sv->setDisplaySettings(osg::DisplaySettings::instance().get());
        sv->setComputeStereoMatricesCallback(new StereoMatrices(display, screen));
      }
}

}  // namespace osteon::osgkit
