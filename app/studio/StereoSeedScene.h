#pragma once
// What the stereo seed view shows, in the world's LPS mm at life size: the three
// slice planes standing where they lie in the volume (textured with the studio's
// slice images: CT, labels, seed discs), every seed as a small sphere in its
// state's colour, and the bones' meshes once there are labels.

#include <array>
#include <memory>
#include <vector>

#include <osg/Geode>
#include <osg/Group>
#include <osg/Texture2D>

#include "StudioView.h"
#include "common/TriangleMesh.h"
#include "osgkit/InteractiveBoneGraph.h"
#include "studio/StudioSession.h"

namespace osteon::studio_app {

class StereoSeedScene {
 public:
  explicit StereoSeedScene(const VolumeGeometry& geometry);

  osg::Group* root() { return root_.get(); }
  // The planes through the view's crosshair with its slice images, and the seeds.
  void showSlices(const StudioView& view, const studio::StudioSession& session);
  void showMeshes(const std::vector<TriangleMesh>& meshes);
  size_t seedsShown() const { return seeds_->getNumDrawables(); }

 private:
  VolumeGeometry geometry_;
  osg::ref_ptr<osg::Group> root_, planes_, bones_;
  osg::ref_ptr<osg::Geode> seeds_;
  std::array<osg::ref_ptr<osg::Texture2D>, 3> textures_;  // by osgkit::SliceAxis
  std::unique_ptr<osgkit::InteractiveBoneGraph> graph_;
};

}  // namespace osteon::studio_app
