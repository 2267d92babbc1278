#pragma once
// What the studio shows, apart from the session: the crosshair the three slice
// views go through, the window/level, and the label overlay's opacity. Headless,
// it writes the slice views as images (save_slices); the window (next) draws the
// same images on its views.

#include <filesystem>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "formats/StudioScript.h"
#include "osgkit/SliceImages.h"
#include "studio/StudioSession.h"

namespace osteon::studio_app {

// Seed marker colours by state: a candidate yellow, a discarded one grey, an
// accepted one in its bone's colour (the palette's until the bone has labels;
// no palette colour looks like a state's: StudioColoursTest).
inline constexpr Rgb kCandidateSeedColour{1, 1, 0};
inline constexpr Rgb kDiscardedSeedColour{0.5, 0.5, 0.5};
Rgb seedColour(const segmentation::SessionSeed& seed, const LabelTable& table, size_t bone_index);
// Every seed of the session where it is, in its state's colour.
std::vector<osgkit::SeedMarker> seedMarkers(const studio::StudioSession& session);

class StudioView {
 public:
  // Starts at the volume's centre, in the bone window.
  explicit StudioView(const VolumeGeometry& geometry);

  // Does a view action (formats::isViewAction) on the session's current state.
  Expected<std::string> perform(const formats::StudioAction& action, const studio::StudioSession& session);

  const Vec3& crosshair() const { return crosshair_lps_mm_; }
  const osgkit::WindowLevel& window() const { return window_; }
  // The slice view along `axis` as shown now: CT, labels, seeds; rows scaled so
  // that each pixel is as tall as it is wide in mm.
  osg::ref_ptr<osg::Image> render(osgkit::SliceAxis axis, const studio::StudioSession& session) const;
  // The same with the CT only: reads neither seeds nor labels (while a worker
  // owns the session).
  osg::ref_ptr<osg::Image> renderCt(osgkit::SliceAxis axis, const studio::StudioSession& session) const;

  // The centre of the voxel under the point (u, v) of the slice view along
  // `axis`, as fractions of its image from the top left; LPS mm.
  Vec3 lpsAt(osgkit::SliceAxis axis, double u, double v, const VolumeGeometry& geometry) const;
  // The crosshair moved `steps` slices along the view's axis, kept in the volume.
  void stepSlice(osgkit::SliceAxis axis, int steps, const VolumeGeometry& geometry);
  void setCrosshair(const Vec3& lps_mm) { crosshair_lps_mm_ = lps_mm; }
  void setWindow(const osgkit::WindowLevel& window) { window_ = window; }
  double overlayOpacity() const { return overlay_opacity_; }
  void setOverlayOpacity(double opacity) { overlay_opacity_ = opacity; }
  // What a session file keeps of the view, and the view set back from it (the
  // crosshair kept inside the volume).
  formats::StudioViewState state() const;
  void restore(const formats::StudioViewState& state, const VolumeGeometry& geometry);

 private:
  osg::ref_ptr<osg::Image> draw(osgkit::SliceAxis axis, const studio::StudioSession& session,
                                bool with_seeds_and_labels) const;

  Vec3 crosshair_lps_mm_;
  osgkit::WindowLevel window_ = osgkit::kBoneWindow;
  double overlay_opacity_ = 0.4;
};

}  // namespace osteon::studio_app
