#include "StudioScreen.h"

#include <osgViewer/Viewer>

#include "StudioScene.h"
#include "osgkit/DisplayWindows.h"
#include "osgkit/ScreenCapture.h"

namespace osteon::studio_app {

Expected<osg::ref_ptr<const osg::Image>> renderStudioScene(StudioScene& scene, int width, int height) {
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
  main->setClearColor(kStudioBackground);
  main->setProjectionMatrixAsOrtho2D(0, 1, 0, 1);
  main->setViewMatrix(osg::Matrix::identity());
  osg::ref_ptr<osgkit::ScreenCapture> capture = new osgkit::ScreenCapture;
  scene.lastCamera()->setFinalDrawCallback(capture);  // drawn last: the whole window is there

  viewer.setSceneData(scene.root());
  viewer.setCameraManipulator(nullptr);
  viewer.realize();
  if (!viewer.isRealized()) return badInput("cannot start OpenGL rendering in the studio's window");
  viewer.frame();
  capture->arm();
  viewer.frame();
  scene.lastCamera()->setFinalDrawCallback(nullptr);
  viewer.setSceneData(nullptr);  // the scene outlives this viewer
  if (!capture->captured()) return internalError("the studio's window could not be read back");
  return osg::ref_ptr<const osg::Image>(capture->image());
}

Status writeStudioScreenshot(const studio::StudioSession& session, const StudioView& view,
                             const std::filesystem::path& path, int width, int height) {
  StudioScene scene(session.ct().smoothed.geometry);
  scene.layout({0, 0, width, height});
  scene.showSlices(view, session);
  if (Status s = scene.showBones(session); !s) return s;
  auto image = renderStudioScene(scene, width, height);
  if (!image) return image.error();
  return osgkit::writeImage(**image, path);
}

}  // namespace osteon::studio_app
