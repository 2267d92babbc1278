#include "StudioScene.h"

#include <algorithm>
#include <cmath>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightSource>
#include <osg/LineWidth>

#include "mesh/BoneMeshing.h"
#include "osgkit/SliceQuads.h"

namespace osteon::studio_app {
namespace {

using osgkit::SliceAxis;
using osgkit::slicePlane;
using osgkit::sliceTexture;
using osgkit::texturedQuad;

constexpr double kMaxZoom = 16;

// A camera drawing into part of the window after the window is cleared.
osg::ref_ptr<osg::Camera> paneCamera() {
  osg::ref_ptr<osg::Camera> camera = new osg::Camera;
  camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera->setRenderOrder(osg::Camera::POST_RENDER);
  camera->setClearMask(GL_DEPTH_BUFFER_BIT);
  camera->setViewMatrix(osg::Matrix::identity());
  return camera;
}

// An empty yellow line drawing over whatever the camera drew before it, hidden.
osg::ref_ptr<osg::Geode> guideGeode() {
  osg::ref_ptr<osg::Geometry> lines = new osg::Geometry;
  lines->setUseDisplayList(false);
  lines->setDataVariance(osg::Object::DYNAMIC);
  lines->setVertexArray(new osg::Vec3Array);
  auto yellow = new osg::Vec4Array(1);
  (*yellow)[0].set(1, 0.9f, 0.2f, 1);
  lines->setColorArray(yellow, osg::Array::BIND_OVERALL);
  lines->addPrimitiveSet(new osg::DrawArrays(GL_LINE_LOOP, 0, 0));
  osg::StateSet* state = lines->getOrCreateStateSet();
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  state->setAttributeAndModes(new osg::LineWidth(2));
  state->setRenderBinDetails(1, "RenderBin");
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(lines);
  geode->setNodeMask(0);
  return geode;
}

StudioPane paneOf(SliceAxis axis) {
  return axis == SliceAxis::Axial     ? StudioPane::Axial
         : axis == SliceAxis::Coronal ? StudioPane::Coronal
                                      : StudioPane::Sagittal;
}

constexpr SliceAxis kAxes[] = {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal};

}  // namespace

std::optional<SliceAxis> sliceAxisOf(StudioPane pane) {
  switch (pane) {
    case StudioPane::Axial:
      return SliceAxis::Axial;
    case StudioPane::Coronal:
      return SliceAxis::Coronal;
    case StudioPane::Sagittal:
      return SliceAxis::Sagittal;
    case StudioPane::ThreeD:
      break;
  }
  return std::nullopt;
}

StudioScene::StudioScene(const VolumeGeometry& geometry)
    : geometry_(geometry), root_(new osg::Group), planes_(new osg::Group), bones_(new osg::Group) {
  for (SliceAxis axis : kAxes) {
    SliceImage& s = slice(axis);
    s.camera = paneCamera();
    s.texture = sliceTexture();
    s.guide = guideGeode();
    root_->addChild(s.camera);
  }
  three_d_ = paneCamera();
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  scene->addChild(planes_);
  scene->addChild(bones_);
  osg::ref_ptr<osg::LightSource> headlight = new osg::LightSource;  // in eye space: a light at the eye
  headlight->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
  headlight->getLight()->setPosition({0, 0, 1, 0});
  headlight->getLight()->setLightNum(0);
  scene->addChild(headlight);
  scene->getOrCreateStateSet()->setMode(GL_LIGHT0, osg::StateAttribute::ON);
  three_d_->addChild(scene);
  root_->addChild(three_d_);
  // From the front, the patient's left and above, as the screenshot always showed it.
  azimuth_ = std::atan2(0.55, 1.0);
  elevation_ = std::asin(0.45 / std::sqrt(0.55 * 0.55 + 1 + 0.45 * 0.45));
  layout({0, 0, 1280, 960});
}

void StudioScene::layout(const PixelRect& area) {
  area_ = area;
  const int half_w = area.width / 2, half_h = area.height / 2;
  if (big_) {  // one view fills the area; the others are not drawn and take no events
    rects_.fill({area.x, area.y, 0, 0});
    rects_[static_cast<size_t>(*big_)] = area;
  } else {
    rects_[static_cast<size_t>(StudioPane::Axial)] = {area.x, area.y + half_h, half_w, area.height - half_h};
    rects_[static_cast<size_t>(StudioPane::ThreeD)] = {area.x + half_w, area.y + half_h, area.width - half_w,
                                                       area.height - half_h};
    rects_[static_cast<size_t>(StudioPane::Sagittal)] = {area.x, area.y, half_w, half_h};
    rects_[static_cast<size_t>(StudioPane::Coronal)] = {area.x + half_w, area.y, area.width - half_w, half_h};
  }
  auto place = [](osg::Camera& camera, const PixelRect& r) {
    camera.setViewport(r.x, r.y, std::max(1, r.width), std::max(1, r.height));
    camera.setNodeMask(r.width > 0 && r.height > 0 ? ~0u : 0u);
  };
  for (SliceAxis axis : kAxes) {
    const PixelRect& r = paneRect(paneOf(axis));
    place(*slice(axis).camera, r);
    project(slice(axis), r);
  }
  place(*three_d_, paneRect(StudioPane::ThreeD));
  aimThreeD();
}

void StudioScene::showOneBig(std::optional<StudioPane> pane) {
  big_ = pane;
  layout(area_);
}

void StudioScene::project(SliceImage& s, const PixelRect& rect) const {
  if (s.width == 0 || s.height == 0) return;
  const double w = s.width, h = s.height,
               aspect = std::max(1, rect.width) / static_cast<double>(std::max(1, rect.height));
  const double half_w = std::max(w, h * aspect) / 2 / s.zoom, half_h = std::max(h, w / aspect) / 2 / s.zoom;
  const double cx = s.centre_u * w, cy = (1 - s.centre_v) * h;
  s.camera->setProjectionMatrixAsOrtho2D(cx - half_w, cx + half_w, cy - half_h, cy + half_h);
}

void StudioScene::place(SliceAxis axis, osg::ref_ptr<osg::Image> image, int64_t index) {
  SliceImage& s = slice(axis);
  const bool resized = image->s() != s.width || image->t() != s.height;
  s.texture->setImage(image.get());
  if (resized) {
    s.width = image->s();
    s.height = image->t();
    const auto wf = static_cast<float>(s.width), hf = static_cast<float>(s.height);
    s.camera->removeChildren(0, s.camera->getNumChildren());
    s.camera->addChild(texturedQuad(s.texture.get(), {0, hf, 0}, {wf, hf, 0}, {wf, 0, 0}, {0, 0, 0}));
    s.camera->addChild(s.guide);
    project(s, paneRect(paneOf(axis)));
  }
  const auto a = static_cast<size_t>(axis);
  if (plane_index_[a] == index) return;
  plane_index_[a] = index;
  planes_->removeChildren(0, planes_->getNumChildren());
  for (SliceAxis each : kAxes)
    if (plane_index_[static_cast<size_t>(each)] >= 0)
      planes_->addChild(
          slicePlane(geometry_, each, plane_index_[static_cast<size_t>(each)], slice(each).texture.get()));
}

void StudioScene::showSlices(const StudioView& view, const studio::StudioSession& session) {
  for (SliceAxis axis : kAxes)
    place(axis, view.render(axis, session), osgkit::sliceThrough(geometry_, axis, view.crosshair()).index);
}

void StudioScene::showCtSlices(const StudioView& view, const studio::StudioSession& session) {
  for (SliceAxis axis : kAxes)
    place(axis, view.renderCt(axis, session), osgkit::sliceThrough(geometry_, axis, view.crosshair()).index);
}

Status StudioScene::showBones(const studio::StudioSession& session) {
  if (session.labels().table.labels.empty()) {
    showMeshes({});
    return {};
  }
  auto meshes = mesh::meshBones(session.labels(), mesh::BoneMeshParams{});
  if (!meshes) return meshes.error();
  showMeshes(meshes->meshes);
  return {};
}

void StudioScene::showMeshes(const std::vector<TriangleMesh>& meshes) {
  bones_->removeChildren(0, bones_->getNumChildren());
  graph_.reset();
  if (meshes.empty()) return;
  graph_ = std::make_unique<osgkit::InteractiveBoneGraph>(meshes);
  bones_->addChild(graph_->root());
}

std::optional<PaneHit> StudioScene::hit(double x, double y) const {
  for (StudioPane pane : {StudioPane::Axial, StudioPane::ThreeD, StudioPane::Sagittal, StudioPane::Coronal}) {
    const PixelRect& r = paneRect(pane);
    if (!r.contains(x, y)) continue;
    PaneHit h;
    h.pane = pane;
    const auto axis = sliceAxisOf(pane);
    if (!axis) return h;
    const SliceImage& s = slices_[static_cast<size_t>(*axis)];
    if (s.width == 0) return h;
    // Back through the pane's orthographic projection to image pixels.
    double left, right, bottom, top, near_plane, far_plane;
    s.camera->getProjectionMatrixAsOrtho(left, right, bottom, top, near_plane, far_plane);
    const double px = left + (x - r.x + 0.5) / r.width * (right - left);
    const double py = bottom + (y - r.y + 0.5) / r.height * (top - bottom);
    h.u = px / s.width;
    h.v = 1 - py / s.height;
    h.on_image = h.u >= 0 && h.u < 1 && h.v >= 0 && h.v < 1;
    return h;
  }
  return std::nullopt;
}

std::pair<double, double> StudioScene::windowPixelOf(StudioPane pane, double u, double v) const {
  const PixelRect& r = paneRect(pane);
  const auto axis = sliceAxisOf(pane);
  if (!axis) return {r.x + r.width / 2.0, r.y + r.height / 2.0};
  const SliceImage& s = slices_[static_cast<size_t>(*axis)];
  double left, right, bottom, top, near_plane, far_plane;
  s.camera->getProjectionMatrixAsOrtho(left, right, bottom, top, near_plane, far_plane);
  const double px = u * s.width, py = (1 - v) * s.height;
  return {r.x + (px - left) / (right - left) * r.width - 0.5, r.y + (py - bottom) / (top - bottom) * r.height - 0.5};
}

void StudioScene::zoom(StudioPane pane, double factor, double u, double v) {
  const auto axis = sliceAxisOf(pane);
  if (!axis) return;
  SliceImage& s = slice(*axis);
  const double zoom = std::clamp(s.zoom * factor, 1.0, kMaxZoom), applied = zoom / s.zoom;
  // The image point under the cursor stays under it.
  s.centre_u = u + (s.centre_u - u) / applied;
  s.centre_v = v + (s.centre_v - v) / applied;
  s.zoom = zoom;
  if (zoom == 1) s.centre_u = s.centre_v = 0.5;
  project(s, paneRect(pane));
}

void StudioScene::pan(StudioPane pane, double du, double dv) {
  const auto axis = sliceAxisOf(pane);
  if (!axis) return;
  SliceImage& s = slice(*axis);
  s.centre_u = std::clamp(s.centre_u - du, 0.0, 1.0);
  s.centre_v = std::clamp(s.centre_v - dv, 0.0, 1.0);
  project(s, paneRect(pane));
}

void StudioScene::orbit(double azimuth, double elevation) {
  azimuth_ += azimuth;
  elevation_ = std::clamp(elevation_ + elevation, -1.5, 1.5);
  aimThreeD();
}

void StudioScene::showGuide(StudioPane pane, double u0, double v0, double u1, double v1, GuideShape shape) {
  hideGuide();
  const auto axis = sliceAxisOf(pane);
  if (!axis) return;
  SliceImage& s = slice(*axis);
  auto pixel = [&](double u, double v) {  // the image's pixels, rows from the bottom as the quad has them
    return osg::Vec3(static_cast<float>(u * s.width), static_cast<float>((1 - v) * s.height), 0);
  };
  auto* lines = static_cast<osg::Geometry*>(s.guide->getDrawable(0));
  auto* corners = static_cast<osg::Vec3Array*>(lines->getVertexArray());
  corners->clear();
  if (shape == GuideShape::Box) {
    for (const osg::Vec3& p : {pixel(u0, v0), pixel(u1, v0), pixel(u1, v1), pixel(u0, v1)}) corners->push_back(p);
  } else {
    corners->push_back(pixel(u0, v0));
    corners->push_back(pixel(u1, v1));
  }
  corners->dirty();
  auto* draw = static_cast<osg::DrawArrays*>(lines->getPrimitiveSet(0));
  draw->setMode(shape == GuideShape::Box ? GL_LINE_LOOP : GL_LINES);
  draw->setCount(static_cast<GLsizei>(corners->size()));
  lines->dirtyBound();
  s.guide->setNodeMask(~0u);
}

void StudioScene::hideGuide() {
  for (SliceImage& s : slices_) s.guide->setNodeMask(0);
}

bool StudioScene::guideShown(StudioPane pane) const {
  const auto axis = sliceAxisOf(pane);
  return axis && slices_[static_cast<size_t>(*axis)].guide->getNodeMask() != 0;
}

void StudioScene::aimThreeD() {
  const osg::BoundingSphere bounds = osgkit::volumeBounds(geometry_);
  const double radius = bounds.radius();
  const osg::Vec3d c = bounds.center();
  const osg::Vec3d towards_eye(std::cos(elevation_) * std::sin(azimuth_), -std::cos(elevation_) * std::cos(azimuth_),
                               std::sin(elevation_));
  three_d_->setViewMatrixAsLookAt(c + towards_eye * (radius / std::sin(osg::DegreesToRadians(15.0)) * 0.8), c,
                                  {0, 0, 1});
  const PixelRect& r = paneRect(StudioPane::ThreeD);
  three_d_->setProjectionMatrixAsPerspective(30, std::max(1, r.width) / static_cast<double>(std::max(1, r.height)), 1,
                                             10 * radius + 1000);
}

}  // namespace osteon::studio_app
