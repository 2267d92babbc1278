#include "StudioView.h"

#include <algorithm>
#include <cmath>

#include "StudioScreen.h"
#include "osgkit/ScreenCapture.h"

namespace osteon::studio_app {
namespace {

using formats::StudioActionKind;

const char* axisName(osgkit::SliceAxis axis) {
  return axis == osgkit::SliceAxis::Axial ? "axial" : axis == osgkit::SliceAxis::Coronal ? "coronal" : "sagittal";
}

// Nearest-neighbour rows so that a pixel's height in mm equals its width.
osg::ref_ptr<osg::Image> squarePixels(const osg::Image& image, double width_mm, double height_mm) {
  const int rows = std::max(1, static_cast<int>(std::lround(image.t() * height_mm / width_mm)));
  if (rows == image.t()) return new osg::Image(image);
  osg::ref_ptr<osg::Image> out = new osg::Image;
  out->allocateImage(image.s(), rows, 1, image.getPixelFormat(), image.getDataType());
  for (int r = 0; r < rows; ++r) {
    const int from = std::min(image.t() - 1, static_cast<int>((r + 0.5) * image.t() / rows));
    std::copy(image.data(0, static_cast<unsigned>(from)),
              image.data(0, static_cast<unsigned>(from)) + image.getRowSizeInBytes(),
              out->data(0, static_cast<unsigned>(r)));
  }
  return out;
}

}  // namespace

Rgb seedColour(const segmentation::SessionSeed& seed, const LabelTable& table, size_t bone_index) {
  switch (seed.state) {
    case SeedState::Candidate:
      return kCandidateSeedColour;
    case SeedState::Discarded:
      return kDiscardedSeedColour;
    case SeedState::Accepted:
      break;
  }
  if (const LabelInfo* bone = table.findByName(seed.bone)) return bone->color;
  return defaultLabelColor(bone_index);
}

// On the voxel nearest the volume's centre: the crosshair is always on a voxel's centre.
StudioView::StudioView(const VolumeGeometry& g)
    : crosshair_lps_mm_(g.indexToLps(
          {std::round((g.size[0] - 1) / 2.0), std::round((g.size[1] - 1) / 2.0), std::round((g.size[2] - 1) / 2.0)})) {}

osg::ref_ptr<osg::Image> StudioView::render(osgkit::SliceAxis axis, const studio::StudioSession& session) const {
  return draw(axis, session, true);
}

osg::ref_ptr<osg::Image> StudioView::renderCt(osgkit::SliceAxis axis, const studio::StudioSession& session) const {
  return draw(axis, session, false);
}

Vec3 StudioView::lpsAt(osgkit::SliceAxis axis, double u, double v, const VolumeGeometry& g) const {
  const auto [width, height] = osgkit::sliceSize(g, axis);
  const auto column = std::clamp<int64_t>(static_cast<int64_t>(std::floor(u * width)), 0, width - 1);
  const auto row = std::clamp<int64_t>(static_cast<int64_t>(std::floor(v * height)), 0, height - 1);
  const Index3 voxel = osgkit::voxelAtPixel(g, osgkit::sliceThrough(g, axis, crosshair_lps_mm_), column, row);
  return g.indexToLps({static_cast<double>(voxel[0]), static_cast<double>(voxel[1]), static_cast<double>(voxel[2])});
}

void StudioView::stepSlice(osgkit::SliceAxis axis, int steps, const VolumeGeometry& g) {
  const int a = osgkit::acrossAxis(axis);
  Vec3 index = g.lpsToIndex(crosshair_lps_mm_);
  index[a] = std::clamp(std::round(index[a]) + steps, 0.0, static_cast<double>(g.size[a] - 1));
  crosshair_lps_mm_ = g.indexToLps(index);
}

formats::StudioViewState StudioView::state() const {
  return {crosshair_lps_mm_, window_.window, window_.level, overlay_opacity_};
}

void StudioView::restore(const formats::StudioViewState& state, const VolumeGeometry& g) {
  Vec3 index = g.lpsToIndex(state.crosshair_lps_mm);
  for (int a = 0; a < 3; ++a) index[a] = std::clamp(index[a], 0.0, static_cast<double>(g.size[a] - 1));
  crosshair_lps_mm_ = g.indexToLps(index);
  window_ = {state.window, state.level};
  overlay_opacity_ = std::clamp(state.overlay_opacity, 0.0, 1.0);
}

std::vector<osgkit::SeedMarker> seedMarkers(const studio::StudioSession& session) {
  std::vector<osgkit::SeedMarker> markers;
  const auto bones = session.seeds().acceptedBones();
  for (size_t id : session.seeds().ids()) {
    const segmentation::SessionSeed seed = *session.seeds().seed(id);
    size_t bone_index = 0;
    while (bone_index < bones.size() && bones[bone_index].name != seed.bone) ++bone_index;
    markers.push_back({seed.seed.lps_mm, seedColour(seed, session.labels().table, bone_index)});
  }
  return markers;
}

osg::ref_ptr<osg::Image> StudioView::draw(osgkit::SliceAxis axis, const studio::StudioSession& session,
                                          bool with_seeds_and_labels) const {
  const CtVolume& ct = session.ct().smoothed;
  const VolumeGeometry& g = ct.geometry;
  const std::vector<osgkit::SeedMarker> markers =
      with_seeds_and_labels ? seedMarkers(session) : std::vector<osgkit::SeedMarker>();
  const bool labelled = with_seeds_and_labels && !session.labels().table.labels.empty();
  const segmentation::BoundaryConfidence* confidence = with_seeds_and_labels ? session.confidence() : nullptr;
  const osgkit::LabelOverlay overlay{labelled ? &session.labels() : nullptr, overlay_opacity_,
                                     confidence ? &confidence->percent : nullptr};
  const auto image =
      osgkit::sliceImage(ct, osgkit::sliceThrough(g, axis, crosshair_lps_mm_), window_, overlay, markers);
  const double across = axis == osgkit::SliceAxis::Sagittal ? g.spacing_mm[1] : g.spacing_mm[0];
  const double down = axis == osgkit::SliceAxis::Axial ? g.spacing_mm[1] : g.spacing_mm[2];
  return squarePixels(*image, across, down);
}

Expected<std::string> StudioView::perform(const formats::StudioAction& a, const studio::StudioSession& session) {
  switch (a.kind) {
    case StudioActionKind::SetCrosshair: {
      crosshair_lps_mm_ = a.at_lps_mm;
      const VolumeGeometry& g = session.ct().smoothed.geometry;
      return "slices axial " + std::to_string(osgkit::sliceThrough(g, osgkit::SliceAxis::Axial, a.at_lps_mm).index) +
             ", coronal " + std::to_string(osgkit::sliceThrough(g, osgkit::SliceAxis::Coronal, a.at_lps_mm).index) +
             ", sagittal " + std::to_string(osgkit::sliceThrough(g, osgkit::SliceAxis::Sagittal, a.at_lps_mm).index);
    }
    case StudioActionKind::SetWindow:
      window_ = a.preset == "bone"          ? osgkit::kBoneWindow
                : a.preset == "soft_tissue" ? osgkit::kSoftTissueWindow
                                            : osgkit::WindowLevel{a.window, a.level};
      return "window " + std::to_string(static_cast<int>(window_.window)) + ", level " +
             std::to_string(static_cast<int>(window_.level)) + " HU";
    case StudioActionKind::SaveSlices: {
      std::string wrote;
      for (osgkit::SliceAxis axis :
           {osgkit::SliceAxis::Axial, osgkit::SliceAxis::Coronal, osgkit::SliceAxis::Sagittal}) {
        const std::filesystem::path path = a.path.string() + "-" + axisName(axis) + ".png";
        if (Status s = osgkit::writeImage(*render(axis, session), path); !s) return s.error();
        wrote += (wrote.empty() ? "" : ", ") + path.string();
      }
      return "wrote " + wrote;
    }
    case StudioActionKind::Screenshot: {
      if (Status s = writeStudioScreenshot(session, *this, a.path); !s) return s.error();
      return "wrote " + a.path.string();
    }
    default:
      return badInput(std::string(formats::actionName(a.kind)) + " is the session's, not the view's");
  }
}

}  // namespace osteon::studio_app
