#pragma once
// Cameras for tests that look at bone graphs without a window.

#include <osg/Camera>

#include "common/Vec3.h"

namespace osteon::test {

// Looking from the front (from −y, LPS anterior) at the origin, head (+z) up,
// 30° field of view; screen right is +x.
inline osg::ref_ptr<osg::Camera> anteriorCamera(double distance_mm = 200) {
  osg::ref_ptr<osg::Camera> camera = new osg::Camera;
  camera->setViewMatrixAsLookAt({0, -distance_mm, 0}, {0, 0, 0}, {0, 0, 1});
  camera->setProjectionMatrixAsPerspective(30, 1, 1, 1000);
  camera->setViewport(0, 0, 400, 400);
  return camera;
}

// Where `world` lands on the camera's image, in normalised device coordinates.
inline Vec3 ndcOf(const osg::Camera& camera, const Vec3& world) {
  const osg::Vec3d p = osg::Vec3d(world[0], world[1], world[2]) * camera.getViewMatrix() * camera.getProjectionMatrix();
  return {p.x(), p.y(), p.z()};
}

}  // namespace osteon::test
