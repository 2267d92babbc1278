#include "StereoSeedScene.h"

#include <algorithm>

#include <osg/ShapeDrawable>

#include "osgkit/SliceQuads.h"

namespace osteon::studio_app {
namespace {

using osgkit::SliceAxis;

constexpr SliceAxis kAxes[] = {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal};

// Large enough to see and point at on a life-size display, never smaller than
// a voxel.
double seedRadiusMm(const VolumeGeometry& g) {
  return std::max(2.0, std::max({g.spacing_mm[0], g.spacing_mm[1], g.spacing_mm[2]}));
}

}  // namespace

StereoSeedScene::StereoSeedScene(const VolumeGeometry& geometry)
    : geometry_(geometry),
      root_(new osg::Group),
      planes_(new osg::Group),
      bones_(new osg::Group),
      seeds_(new osg::Geode) {
  for (auto& texture : textures_) texture = osgkit::sliceTexture();
  root_->addChild(planes_);
  root_->addChild(seeds_);
  root_->addChild(bones_);
}

void StereoSeedScene::showSlices(const StudioView& view, const studio::StudioSession& session) {
  planes_->removeChildren(0, planes_->getNumChildren());
  for (SliceAxis axis : kAxes) {
    osg::Texture2D* texture = textures_[static_cast<size_t>(axis)].get();
    texture->setImage(view.render(axis, session).get());
    planes_->addChild(
        osgkit::slicePlane(geometry_, axis, osgkit::sliceThrough(geometry_, axis, view.crosshair()).index, texture));
  }
  seeds_->removeDrawables(0, seeds_->getNumDrawables());
  osg::ref_ptr<osg::TessellationHints> coarse = new osg::TessellationHints;
  coarse->setDetailRatio(0.4f);  // hundreds of spheres of a few mm: a few dozen triangles each
  const double radius = seedRadiusMm(geometry_);
  for (const osgkit::SeedMarker& m : seedMarkers(session)) {
    const osg::Vec3 centre(static_cast<float>(m.lps_mm[0]), static_cast<float>(m.lps_mm[1]),
                           static_cast<float>(m.lps_mm[2]));
    osg::ref_ptr<osg::ShapeDrawable> sphere =
        new osg::ShapeDrawable(new osg::Sphere(centre, static_cast<float>(radius)), coarse.get());
    sphere->setColor(osg::Vec4(static_cast<float>(m.colour[0]), static_cast<float>(m.colour[1]),
                               static_cast<float>(m.colour[2]), 1));
    seeds_->addDrawable(sphere);
  }
}

void StereoSeedScene::showMeshes(const std::vector<TriangleMesh>& meshes) {
  bones_->removeChildren(0, bones_->getNumChildren());
  graph_.reset();
  if (meshes.empty()) return;
  graph_ = std::make_unique<osgkit::InteractiveBoneGraph>(meshes);
  bones_->addChild(graph_->root());
}

}  // namespace osteon::studio_app
