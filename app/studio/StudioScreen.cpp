#include "StudioScreen.h"

#include <algorithm>
#include <cmath>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LightSource>
#include <osg/Texture2D>
#include <osgViewer/Viewer>

#include "mesh/BoneMeshing.h"
#include "osgkit/DisplayWindows.h"
#include "osgkit/InteractiveBoneGraph.h"
#include "osgkit/ScreenCapture.h"

namespace osteon::studio_app {
namespace {

using osgkit::SliceAxis;

const osg::Vec4 kBackground(0.12f, 0.13f, 0.16f, 1);

// A quad with corners a, b, c, d (counter-clockwise from the image's top left)
// showing `image`, unlit, both sides, pixels as they are (no filtering).
osg::ref_ptr<osg::Geode> texturedQuad(osg::Image* image, const osg::Vec3& top_left, const osg::Vec3& top_right,
                                      const osg::Vec3& bottom_right, const osg::Vec3& bottom_left) {
  osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
  auto corners = new osg::Vec3Array;
  for (const osg::Vec3& v : {bottom_left, bottom_right, top_right, top_left}) corners->push_back(v);
  auto uv = new osg::Vec2Array;
  for (const osg::Vec2& t : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)}) uv->push_back(t);
  quad->setVertexArray(corners);
  quad->setTexCoordArray(0, uv);
  auto white = new osg::Vec4Array(1);
  (*white)[0].set(1, 1, 1, 1);
  quad->setColorArray(white, osg::Array::BIND_OVERALL);
  quad->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image);
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::NEAREST);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::NEAREST);
  texture->setResizeNonPowerOfTwoHint(false);
  osg::StateSet* state = quad->getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture);
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(quad);
  return geode;
}

// A camera drawing into one quarter of the window, after the window is cleared.
osg::ref_ptr<osg::Camera> quarter(int column, int row, int width, int height) {
  osg::ref_ptr<osg::Camera> camera = new osg::Camera;
  camera->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera->setRenderOrder(osg::Camera::POST_RENDER);
  camera->setClearMask(GL_DEPTH_BUFFER_BIT);
  camera->setViewport(column * width / 2, (1 - row) * height / 2, width / 2, height / 2);
  camera->setViewMatrix(osg::Matrix::identity());
  return camera;
}

// A slice view: its image, letterboxed in the quarter, square pixels kept.
osg::ref_ptr<osg::Camera> sliceQuarter(osg::Image* image, int column, int row, int width, int height) {
  osg::ref_ptr<osg::Camera> camera = quarter(column, row, width, height);
  const double w = image->s(), h = image->t(), aspect = (width / 2.0) / (height / 2.0);
  const double half_w = std::max(w, h * aspect) / 2, half_h = std::max(h, w / aspect) / 2;
  camera->setProjectionMatrixAsOrtho2D(w / 2 - half_w, w / 2 + half_w, h / 2 - half_h, h / 2 + half_h);
  const auto wf = static_cast<float>(w), hf = static_cast<float>(h);
  camera->addChild(texturedQuad(image, {0, hf, 0}, {wf, hf, 0}, {wf, 0, 0}, {0, 0, 0}));
  return camera;
}

// The slice plane of `view` in place (LPS mm), showing its slice image.
osg::ref_ptr<osg::Geode> slicePlane(const VolumeGeometry& g, SliceAxis axis, int64_t index, osg::Image* image) {
  const double nx = g.size[0] - 0.5, ny = g.size[1] - 0.5, nz = g.size[2] - 0.5, s = static_cast<double>(index);
  auto lps = [&](double i, double j, double k) {
    const Vec3 p = g.indexToLps({i, j, k});
    return osg::Vec3(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  };
  switch (axis) {  // corners as the view shows them: top left, top right, bottom right, bottom left
    case SliceAxis::Axial:
      return texturedQuad(image, lps(-0.5, -0.5, s), lps(nx, -0.5, s), lps(nx, ny, s), lps(-0.5, ny, s));
    case SliceAxis::Coronal:
      return texturedQuad(image, lps(-0.5, s, nz), lps(nx, s, nz), lps(nx, s, -0.5), lps(-0.5, s, -0.5));
    case SliceAxis::Sagittal:
      return texturedQuad(image, lps(s, -0.5, nz), lps(s, ny, nz), lps(s, ny, -0.5), lps(s, -0.5, -0.5));
  }
  return nullptr;
}

}  // namespace

Status writeStudioScreenshot(const studio::StudioSession& session, const StudioView& view,
                             const std::filesystem::path& path, int width, int height) {
  const VolumeGeometry& g = session.ct().smoothed.geometry;
  device::WindowConfig window;
  window.name = "studio";
  window.width = width;
  window.height = height;
  auto context = osgkit::openWindow(window, false, true);
  if (!context) return context.error();

  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  osg::Camera* main = viewer.getCamera();
  main->setGraphicsContext(context->get());
  main->setViewport(0, 0, width, height);
  main->setClearColor(kBackground);
  main->setProjectionMatrixAsOrtho2D(0, 1, 0, 1);
  main->setViewMatrix(osg::Matrix::identity());

  osg::ref_ptr<osg::Group> root = new osg::Group;
  osg::ref_ptr<osg::Group> planes = new osg::Group;
  const struct {
    SliceAxis axis;
    int column, row;
  } slices[] = {{SliceAxis::Axial, 0, 0}, {SliceAxis::Sagittal, 0, 1}, {SliceAxis::Coronal, 1, 1}};
  for (const auto& s : slices) {
    osg::ref_ptr<osg::Image> image = view.render(s.axis, session);
    root->addChild(sliceQuarter(image.get(), s.column, s.row, width, height));
    planes->addChild(slicePlane(g, s.axis, osgkit::sliceThrough(g, s.axis, view.crosshair()).index, image.get()));
  }

  // The 3D view: the bones as `osteon mesh` makes them, and the planes.
  osg::ref_ptr<osg::Camera> three_d = quarter(1, 0, width, height);
  osg::ref_ptr<osg::Group> scene = new osg::Group;
  scene->addChild(planes);
  std::unique_ptr<osgkit::InteractiveBoneGraph> graph;
  if (!session.labels().table.labels.empty()) {
    auto meshes = mesh::meshBones(session.labels(), mesh::BoneMeshParams{});
    if (!meshes) return meshes.error();
    graph = std::make_unique<osgkit::InteractiveBoneGraph>(meshes->meshes);
    scene->addChild(graph->root());
  }
  const Vec3 centre = g.indexToLps({(g.size[0] - 1) / 2.0, (g.size[1] - 1) / 2.0, (g.size[2] - 1) / 2.0});
  const double radius =
      0.5 * std::sqrt(std::pow(g.size[0] * g.spacing_mm[0], 2) + std::pow(g.size[1] * g.spacing_mm[1], 2) +
                      std::pow(g.size[2] * g.spacing_mm[2], 2));
  const osg::Vec3d c(centre[0], centre[1], centre[2]);
  osg::Vec3d towards_eye(0.55, -1, 0.45);  // from the front, the patient's left and above
  towards_eye.normalize();
  three_d->setViewMatrixAsLookAt(c + towards_eye * (radius / std::sin(osg::DegreesToRadians(15.0)) * 0.8), c,
                                 {0, 0, 1});
  three_d->setProjectionMatrixAsPerspective(30, static_cast<double>(width) / height, 1, 10 * radius + 1000);
  osg::ref_ptr<osg::LightSource> headlight = new osg::LightSource;  // in eye space: a light at the eye
  headlight->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
  headlight->getLight()->setPosition({0, 0, 1, 0});
  headlight->getLight()->setLightNum(0);
  scene->addChild(headlight);
  scene->getOrCreateStateSet()->setMode(GL_LIGHT0, osg::StateAttribute::ON);
  three_d->addChild(scene);
  osg::ref_ptr<osgkit::ScreenCapture> capture = new osgkit::ScreenCapture;
  three_d->setFinalDrawCallback(capture);  // drawn last: the whole window is there
  root->addChild(three_d);

  viewer.setSceneData(root);
  viewer.setCameraManipulator(nullptr);
  viewer.realize();
  if (!viewer.isRealized()) return badInput("cannot start OpenGL rendering in the studio's window");
  viewer.frame();
  capture->arm();
  viewer.frame();
  if (!capture->captured()) return internalError("the studio's window could not be read back");
  return osgkit::writeImage(*capture->image(), path);
}

}  // namespace osteon::studio_app
