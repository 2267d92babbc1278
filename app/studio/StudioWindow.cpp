#include "StudioWindow.h"

#include <chrono>
#include <thread>

#include <osgViewer/Viewer>

#include "BackgroundMesher.h"
#include "ImGuiLayer.h"
#include "StudioInput.h"
#include "StudioPanels.h"
#include "StudioScene.h"
#include "StudioScreen.h"
#include "StudioUi.h"
#include "osgkit/DisplayWindows.h"

namespace osteon::studio_app {

namespace {

// The worker's news drawn: the slices (the CT alone while a worker owns the labels)
// and the 3D view's meshes as the mesher finishes them.
void showWhatChanged(StudioController& controller, StudioScene& scene, BackgroundMesher& mesher,
                     std::vector<TriangleMesh>& shown) {
  const studio::StudioSession& session = controller.session();
  controller.poll();
  if (!controller.busy()) {
    if (controller.takeLabelsChanged()) mesher.request(session.labels());
    if (controller.takeSlicesChanged()) scene.showSlices(controller.view(), session);
  } else if (controller.takeSlicesChanged()) {
    scene.showCtSlices(controller.view(), session);
  }
  if (auto made = mesher.take()) {
    if (*made) {
      scene.showMeshes(**made);
      shown = std::move(**made);
    } else {
      controller.say("the 3D view's bones: " + made->error().message);
    }
  }
}

// Build models waits for the meshes of the labels as they are: nothing running or
// waiting on the worker or the mesher, and the mesher's last result taken.
bool modelsReady(StudioController& controller, StudioScene& scene, BackgroundMesher& mesher,
                 std::vector<TriangleMesh>& shown) {
  if (controller.busy() || mesher.busy()) return false;
  showWhatChanged(controller, scene, mesher, shown);  // what the mesher finished since
  return !mesher.busy();
}

}  // namespace

Expected<StudioWindowEnd> runStudioWindow(StudioController& controller, const StudioWindowOptions& options) {
  device::WindowConfig window;
  window.name = options.title;
  window.width = options.width;
  window.height = options.height;
  auto context = osgkit::openWindow(window, false, false);
  if (!context) return context.error();

  const studio::StudioSession& session = controller.session();
  controller.showAllAgain();
  // The 3D view's meshes; waits for the meshing under way when the window closes.
  BackgroundMesher mesher(session.ct().smoothed.geometry, options.mesh);
  std::vector<TriangleMesh> shown;  // the meshes the 3D view shows now
  StudioScene scene(session.ct().smoothed.geometry);
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(scene.root());

  StudioUi ui(controller, scene);  // the panels are built while the frame draws
  const osg::ref_ptr<ImGuiLayer>& imgui = ui.imgui;
  const osg::ref_ptr<StudioInput>& input = ui.input;
  root->addChild(imgui->camera());

  osgViewer::Viewer viewer;
  viewer.setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer.setKeyEventSetsDone(0);  // Esc is the studio's: it cancels work first
  osg::Camera* main = viewer.getCamera();
  main->setGraphicsContext(context->get());
  main->setViewport(0, 0, options.width, options.height);
  main->setClearColor(kStudioBackground);
  main->setProjectionMatrixAsOrtho2D(0, 1, 0, 1);
  main->setViewMatrix(osg::Matrix::identity());
  viewer.setSceneData(root);
  viewer.setCameraManipulator(nullptr);
  viewer.addEventHandler(imgui);  // first: ImGui sees every event
  viewer.addEventHandler(input);
  viewer.realize();
  if (!viewer.isRealized()) return badInput("cannot start OpenGL rendering in the studio's window");

  controller.forgetBuildModels();  // asked for in the window before this one
  int laid_out_w = 0, laid_out_h = 0;
  bool building = false, models_ready = false;  // Build models asked for; its meshes made
  // Esc, Seeds in stereo, or Build models once its meshes are those of the labels as they are.
  auto windowEnds = [&] {
    if (!input->quitRequested()) return false;
    if (!input->buildModelsRequested()) return true;
    if (!building) {
      building = true;
      controller.say("build models: meshing " + std::to_string(session.labels().table.labels.size()) +
                     " bones … (the handling view opens when they are done)");
    }
    return models_ready || (models_ready = modelsReady(controller, scene, mesher, shown));
  };
  while (!viewer.done() && !windowEnds()) {
    const osg::GraphicsContext::Traits* traits = (*context)->getTraits();
    if (traits->width != laid_out_w || traits->height != laid_out_h) {
      laid_out_w = traits->width;
      laid_out_h = traits->height;
      main->setViewport(0, 0, laid_out_w, laid_out_h);
      imgui->camera()->setViewport(0, 0, laid_out_w, laid_out_h);
      scene.layout(
          {0, kStatusHeightPx, std::max(1, laid_out_w - kPanelWidthPx), std::max(1, laid_out_h - kStatusHeightPx)});
    }
    const auto frame_start = std::chrono::steady_clock::now();
    showWhatChanged(controller, scene, mesher, shown);
    viewer.frame();
    if (options.after_frame) {
      const double frame_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
      if (!options.after_frame(controller, frame_ms)) break;
    }
    // At most 60 frames a second while something moves or a worker runs; idle, a
    // few a second (the events still come in at once): the studio does not burn a core.
    const bool idle = !controller.busy() && !mesher.busy() && !viewer.checkEvents();
    std::this_thread::sleep_for(std::chrono::milliseconds(idle ? 50 : 16));
  }
  controller.cancel();
  if (!controller.busy())  // the view as it was left
    if (Status s = controller.saveSession(); !s) return s.error();
  if (input->buildModelsRequested()) {
    if (options.built_models) *options.built_models = std::move(shown);
    return StudioWindowEnd::BuildModels;
  }
  return input->stereoSeedsRequested() ? StudioWindowEnd::StereoSeeds : StudioWindowEnd::Closed;
}

}  // namespace osteon::studio_app
