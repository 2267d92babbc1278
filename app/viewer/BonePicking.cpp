#include "BonePicking.h"

#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

namespace osteon::viewer {

std::optional<Pick> pickBone(osg::Camera& camera, const InteractiveScene& scene, double x_ndc, double y_ndc) {
  // The ray in world coordinates, from the near to the far plane: the scene root
  // holds no camera, so the intersector must start in the root's own frame.
  const osg::Matrixd to_world = osg::Matrixd::inverse(camera.getViewMatrix() * camera.getProjectionMatrix());
  const osg::Vec3d near_point = osg::Vec3d(x_ndc, y_ndc, -1) * to_world;
  const osg::Vec3d far_point = osg::Vec3d(x_ndc, y_ndc, 1) * to_world;
  osg::ref_ptr<osgUtil::LineSegmentIntersector> ray =
      new osgUtil::LineSegmentIntersector(osgUtil::Intersector::MODEL, near_point, far_point);
  osgUtil::IntersectionVisitor visitor(ray.get());
  visitor.setTraversalMask(kPickableMask);
  scene.root()->accept(visitor);
  for (const osgUtil::LineSegmentIntersector::Intersection& hit : ray->getIntersections()) {
    if (auto bone = scene.boneOf(hit.nodePath)) {
      const osg::Vec3d p = hit.getWorldIntersectPoint();
      return Pick{*bone, {p.x(), p.y(), p.z()}};
    }
  }
  return std::nullopt;
}

}  // namespace osteon::viewer
