#pragma once
// A camera frame, input events and an action adapter for viewer tests without a window.

#include <osg/Camera>

#include "BoneDrag.h"
#include "support/OsgCameras.h"
#include "support/OsgEvents.h"

namespace osteon::test {

inline viewer::CameraFrame frameOf(const osg::Camera& camera) {
  return {camera.getViewMatrix(), camera.getProjectionMatrix()};
}

}  // namespace osteon::test
