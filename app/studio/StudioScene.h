#pragma once
// The studio's four views in 3D Slicer's four-up layout: axial top left, the 3D
// view top right (the bones and the three slice planes in place), sagittal bottom
// left, coronal bottom right. Each slice view shows its image letterboxed with
// square pixels, zoomed and panned on its own; the 3D view orbits the volume's
// centre. The window's screenshot and its interactive run share this scene.

#include <array>
#include <memory>
#include <optional>

#include <osg/Camera>
#include <osg/Group>
#include <osg/Texture2D>

#include "StudioView.h"
#include "common/Expected.h"
#include "osgkit/InteractiveBoneGraph.h"
#include "studio/StudioSession.h"

namespace osteon::studio_app {

enum class StudioPane { Axial, ThreeD, Sagittal, Coronal };

// A window area in pixels, from the window's bottom left as OpenGL counts.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(double px, double py) const { return px >= x && px < x + width && py >= y && py < y + height; }
};

// Where a window pixel falls: its pane and, on a slice view, the fractions
// across the slice's image from its top left (on_image when both are in [0, 1)).
struct PaneHit {
  StudioPane pane = StudioPane::ThreeD;
  double u = 0, v = 0;
  bool on_image = false;
};

std::optional<osgkit::SliceAxis> sliceAxisOf(StudioPane pane);

// What a drag on a slice view draws while it goes on: the box that selects seeds,
// or the line of a seed's move or of a cut.
enum class GuideShape { Box, Line };

class StudioScene {
 public:
  explicit StudioScene(const VolumeGeometry& geometry);

  osg::Group* root() { return root_.get(); }
  // Places the four views in `area` (the window's, less the panels).
  void layout(const PixelRect& area);
  // One view filling the area (3D Slicer's "one up"), or, with none, the four.
  void showOneBig(std::optional<StudioPane> pane);
  std::optional<StudioPane> bigPane() const { return big_; }
  const PixelRect& paneRect(StudioPane pane) const { return rects_[static_cast<size_t>(pane)]; }

  // The slice images as the view shows them now, and the planes moved to them.
  void showSlices(const StudioView& view, const studio::StudioSession& session);
  // The slices without the session's seeds and labels (while a worker owns it).
  void showCtSlices(const StudioView& view, const studio::StudioSession& session);
  // The labels' bones as `osteon mesh` makes them; none when there are no labels.
  Status showBones(const studio::StudioSession& session);
  // The bones' meshes made elsewhere (BackgroundMesher), in place of those shown.
  void showMeshes(const std::vector<TriangleMesh>& meshes);
  // The three slice planes in the 3D view, which hide the bones behind them.
  void setPlanesVisible(bool visible) { planes_->setNodeMask(visible ? ~0u : 0u); }
  bool planesVisible() const { return planes_->getNodeMask() != 0; }

  // Window pixel (x from the left, y from the bottom) → pane, image fractions.
  std::optional<PaneHit> hit(double x, double y) const;
  // The window pixel showing the point (u, v) of a slice view's image; the
  // inverse of hit().
  std::pair<double, double> windowPixelOf(StudioPane pane, double u, double v) const;
  // Zoom about the image point (u, v) by `factor` (> 1 closer), pan by a
  // fraction of the pane; 1 and no pan is the whole slice.
  void zoom(StudioPane pane, double factor, double u, double v);
  void pan(StudioPane pane, double du, double dv);
  // The 3D view turned by `azimuth` and `elevation`, radians.
  void orbit(double azimuth, double elevation);
  // A guide over one slice view from (u0, v0) to (u1, v1), image fractions as
  // PaneHit has them; it replaces any other guide. hideGuide() takes it away.
  void showGuide(StudioPane pane, double u0, double v0, double u1, double v1, GuideShape shape);
  void hideGuide();
  bool guideShown(StudioPane pane) const;

  osg::Camera* lastCamera() { return three_d_.get(); }  // drawn last of the four

 private:
  struct SliceImage {
    osg::ref_ptr<osg::Camera> camera;
    osg::ref_ptr<osg::Texture2D> texture;
    int width = 0, height = 0;  // of the image, pixels
    double zoom = 1, centre_u = 0.5, centre_v = 0.5;
    osg::ref_ptr<osg::Geode> guide;  // drawn over the image; hidden by its node mask
  };
  void place(osgkit::SliceAxis axis, osg::ref_ptr<osg::Image> image, int64_t index);
  void project(SliceImage& slice, const PixelRect& rect) const;
  void aimThreeD();
  SliceImage& slice(osgkit::SliceAxis axis) { return slices_[static_cast<size_t>(axis)]; }

  VolumeGeometry geometry_;
  osg::ref_ptr<osg::Group> root_, planes_, bones_;
  osg::ref_ptr<osg::Camera> three_d_;
  std::array<SliceImage, 3> slices_;  // by SliceAxis
  std::array<PixelRect, 4> rects_;    // by StudioPane
  std::array<int64_t, 3> plane_index_{-1, -1, -1};
  std::unique_ptr<osgkit::InteractiveBoneGraph> graph_;
  double azimuth_ = 0, elevation_ = 0;
  PixelRect area_;
  std::optional<StudioPane> big_;
};

}  // namespace osteon::studio_app
