#include "BoneDrag.h"

#include <cmath>

namespace osteon::viewer {
namespace {

osg::Vec3d toOsg(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 fromOsg(const osg::Vec3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

CameraAxes cameraAxes(const CameraFrame& camera) {
  const osg::Matrixd& v = camera.view;  // OSG multiplies row vectors: the world axes are its columns
  return {normalized({v(0, 0), v(1, 0), v(2, 0)}), normalized({v(0, 1), v(1, 1), v(2, 1)}),
          normalized({v(0, 2), v(1, 2), v(2, 2)})};
}

Vec3 projectToNdc(const Vec3& world, const CameraFrame& camera) {
  return fromOsg(toOsg(world) * camera.view * camera.projection);  // osg divides by w
}

Pose translatedInViewPlane(const Pose& start, const Vec3& anchor_world, double from_x, double from_y, double to_x,
                           double to_y, const CameraFrame& camera) {
  const osg::Matrixd to_world = osg::Matrixd::inverse(camera.view * camera.projection);
  const double depth = projectToNdc(anchor_world, camera)[2];
  const Vec3 from = fromOsg(osg::Vec3d(from_x, from_y, depth) * to_world);
  const Vec3 to = fromOsg(osg::Vec3d(to_x, to_y, depth) * to_world);
  Pose moved = start;
  moved.translation_mm = start.translation_mm + (to - from);
  return moved;
}

Pose translatedAlongView(const Pose& start, double mm, const CameraFrame& camera) {
  Pose moved = start;
  moved.translation_mm = start.translation_mm + mm * cameraAxes(camera).back;
  return moved;
}

Pose rotatedAbout(const Pose& start, const Vec3& centre_world, const Vec3& axis, double degrees) {
  const Mat3 r = axisAngleRotation(axis, degrees * M_PI / 180.0);
  Pose moved;
  moved.rotation = r * start.rotation;
  // world' = R (world - c) + c, with world = start(p).
  moved.translation_mm = r * (start.translation_mm - centre_world) + centre_world;
  return moved;
}

Pose rotatedByDrag(const Pose& start, const Vec3& centre_world, double dx_ndc, double dy_ndc, double degrees_per_unit,
                   const CameraFrame& camera) {
  const CameraAxes axes = cameraAxes(camera);
  const double amount = std::hypot(dx_ndc, dy_ndc);
  if (amount == 0) return start;
  // Dragging right turns the front of the bone right: about `up`; dragging up, about `-right`.
  const Vec3 axis = normalized((dx_ndc / amount) * axes.up + (-dy_ndc / amount) * axes.right);
  return rotatedAbout(start, centre_world, axis, amount * degrees_per_unit);
}

}  // namespace osteon::viewer
