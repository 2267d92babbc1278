#include "HeadTrackedDisplay.h"

#include <osg/DisplaySettings>
#include <osg/View>
#include <osgViewer/Renderer>

#include "common/Text.h"
#include "device/OffAxisProjection.h"

namespace osteon::viewer {
namespace {

constexpr double kNearMm = 20;
constexpr double kFarFactor = 20;  // far plane at this many viewing distances

struct StereoMatrices : osgUtil::SceneView::ComputeStereoMatricesCallback {
  explicit StereoMatrices(HeadTrackedDisplay& d) : display(&d) {}
  osg::Matrixd computeLeftEyeProjection(const osg::Matrixd&) const override { return display->eyeProjection(-1); }
  osg::Matrixd computeLeftEyeView(const osg::Matrixd&) const override { return display->eyeView(-1); }
  osg::Matrixd computeRightEyeProjection(const osg::Matrixd&) const override { return display->eyeProjection(1); }
  osg::Matrixd computeRightEyeView(const osg::Matrixd&) const override { return display->eyeView(1); }
  osg::ref_ptr<HeadTrackedDisplay> display;
};

}  // namespace

Expected<StereoMode> parseStereoMode(const std::string& name) {
  const std::string n = toLower(name);
  if (n == "mono" || n == "off") return StereoMode::Mono;
  if (n == "quad-buffer" || n == "quad") return StereoMode::QuadBuffer;
  if (n == "anaglyph") return StereoMode::Anaglyph;
  if (n == "side-by-side") return StereoMode::SideBySide;
  if (n == "top-bottom") return StereoMode::TopBottom;
  if (n == "row-interleaved") return StereoMode::RowInterleaved;
  if (n == "column-interleaved") return StereoMode::ColumnInterleaved;
  if (n == "checkerboard") return StereoMode::Checkerboard;
  return badInput(std::string("--stereo: unknown mode '") + name + "' (" + stereoModeNames() + ")");
}

const char* stereoModeNames() {
  return "mono, quad-buffer, anaglyph, side-by-side, top-bottom, row-interleaved, column-interleaved, checkerboard";
}

HeadTrackedDisplay::HeadTrackedDisplay(const DisplayGeometry& geometry, std::unique_ptr<device::TrackerDevice> tracker)
    : geometry_(geometry), tracker_(std::move(tracker)) {
  head_.translation_mm = {0, 0, geometry.viewing_distance_mm};
}

void HeadTrackedDisplay::updateCamera(osg::Camera& camera, const osg::Matrixd& trackball_view, double time_s) {
  if (tracker_) {
    state_ = tracker_->poll(has_fixed_time_ ? fixed_time_s_ : time_s);
    if (state_.connected && state_.head && state_.head->translation_mm[2] > 1) head_ = *state_.head;
  }
  // The trackball's eye sits at the viewing position: display = its eye space moved
  // back by the viewing distance (row vectors: the translation comes last).
  world_to_display_ = trackball_view * osg::Matrixd::translate(0, 0, geometry_.viewing_distance_mm);
  camera.setViewMatrix(viewFrom(head_.translation_mm));
  camera.setProjectionMatrix(projectionFrom(head_.translation_mm));
}

Vec3 HeadTrackedDisplay::eye(int which) const {
  const device::EyePair eyes = device::eyesOf(head_.translation_mm, head_.rotation, geometry_.interpupillary_mm);
  return which < 0 ? eyes.left_mm : eyes.right_mm;
}

osg::Matrixd HeadTrackedDisplay::viewFrom(const Vec3& e) const {
  // The screen faces +z in display space, so each eye looks along −z, unrotated.
  return world_to_display_ * osg::Matrixd::translate(-e[0], -e[1], -e[2]);
}

osg::Matrixd HeadTrackedDisplay::projectionFrom(const Vec3& e) const {
  const double w = geometry_.screen_width_mm / 2, h = geometry_.screen_height_mm / 2;
  const device::ScreenRect screen{{-w, -h, 0}, {w, -h, 0}, {-w, h, 0}};
  const device::Frustum f =
      device::offAxisView(screen, e, kNearMm, kFarFactor * geometry_.viewing_distance_mm).frustum;
  return osg::Matrixd::frustum(f.left, f.right, f.bottom, f.top, f.near_mm, f.far_mm);
}

std::string HeadTrackedDisplay::trackerStatus() const {
  if (!tracker_) return "";
  std::string line = tracker_->describe() + (state_.connected ? ": connected" : ": LOST (no data)");
  if (state_.packets || state_.dropped)
    line += ", " + std::to_string(state_.packets) + " packets, " + std::to_string(state_.dropped) + " dropped";
  return line;
}

osg::Matrixd HeadTrackedDisplay::eyeView(int which) const { return viewFrom(eye(which)); }
osg::Matrixd HeadTrackedDisplay::eyeProjection(int which) const { return projectionFrom(eye(which)); }

void HeadTrackedManipulator::updateCamera(osg::Camera& camera) {
  const osg::View* view = camera.getView();
  const double t = view && view->getFrameStamp() ? view->getFrameStamp()->getReferenceTime() : 0;
  display_->updateCamera(camera, getInverseMatrix(), t);
}

void configureStereo(osg::Camera& camera, StereoMode mode, HeadTrackedDisplay& display) {
  osg::ref_ptr<osg::DisplaySettings> ds = new osg::DisplaySettings(*osg::DisplaySettings::instance());
  ds->setStereo(mode != StereoMode::Mono);
  ds->setEyeSeparation(static_cast<float>(display.geometry().interpupillary_mm));
  ds->setScreenWidth(static_cast<float>(display.geometry().screen_width_mm));
  ds->setScreenHeight(static_cast<float>(display.geometry().screen_height_mm));
  ds->setScreenDistance(static_cast<float>(display.geometry().viewing_distance_mm));
  ds->setUseSceneViewForStereoHint(true);
  switch (mode) {
    case StereoMode::Mono: break;
    case StereoMode::QuadBuffer: ds->setStereoMode(osg::DisplaySettings::QUAD_BUFFER); break;
    case StereoMode::Anaglyph: ds->setStereoMode(osg::DisplaySettings::ANAGLYPHIC); break;
    case StereoMode::SideBySide: ds->setStereoMode(osg::DisplaySettings::HORIZONTAL_SPLIT); break;
    case StereoMode::TopBottom: ds->setStereoMode(osg::DisplaySettings::VERTICAL_SPLIT); break;
    case StereoMode::RowInterleaved: ds->setStereoMode(osg::DisplaySettings::HORIZONTAL_INTERLACE); break;
    case StereoMode::ColumnInterleaved: ds->setStereoMode(osg::DisplaySettings::VERTICAL_INTERLACE); break;
    case StereoMode::Checkerboard: ds->setStereoMode(osg::DisplaySettings::CHECKERBOARD); break;
  }
  ds->setSplitStereoAutoAdjustAspectRatio(false);
  camera.setDisplaySettings(ds);
  if (auto* renderer = dynamic_cast<osgViewer::Renderer*>(camera.getRenderer()))
    for (unsigned i = 0; i < 2; ++i)
      if (osgUtil::SceneView* sv = renderer->getSceneView(i)) {
        sv->setDisplaySettings(ds);
        sv->setComputeStereoMatricesCallback(new StereoMatrices(display));
      }
}

}  // namespace osteon::viewer
