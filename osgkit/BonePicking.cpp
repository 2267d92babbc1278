#include "osgkit/BonePicking.h"

#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

namespace osteon::osgkit {

std::optional<Pick> pickAlongSegment(const InteractiveBoneGraph& scene, const Vec3& from, const Vec3& to) {
  // The scene root holds no camera, so the intersector works in the root's own frame.
  osg::ref_ptr<osgUtil::LineSegmentIntersector> ray = new osgUtil::LineSegmentIntersector(
      osgUtil::Intersector::MODEL, osg::Vec3d(from[0], from[1], from[2]), osg::Vec3d(to[0], to[1], to[2]));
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

std::optional<Pick> pickBone(osg::Camera& camera, const InteractiveBoneGraph& scene, double x_ndc, double y_ndc) {
  // The ray from the near to the far plane, in world coordinates.
  const osg::Matrixd to_world = osg::Matrixd::inverse(camera.getViewMatrix() * camera.getProjectionMatrix());
  const osg::Vec3d near_point = osg::Vec3d(x_ndc, y_ndc, -1) * to_world;
  const osg::Vec3d far_point = osg::Vec3d(x_ndc, y_ndc, 1) * to_world;
  return pickAlongSegment(scene, {near_point.x(), near_point.y(), near_point.z()},
                          {far_point.x(), far_point.y(), far_point.z()});
}

}  // namespace osteon::osgkit
