#pragma once
// The geometry of moving a bone with the mouse, in a camera's frame. Cursor
// positions are normalised device coordinates (x, y in [-1, 1], y up), as
// osgGA's getXnormalized/getYnormalized give them.

#include <osg/Matrixd>

#include "common/Pose.h"

namespace osteon::viewer {

struct CameraFrame {
  osg::Matrixd view;        // world (LPS mm) → eye
  osg::Matrixd projection;  // eye → clip
};

// The camera's axes in world coordinates: right and up on the screen, and back
// (from the scene towards the eye).
struct CameraAxes {
  Vec3 right, up, back;
};
CameraAxes cameraAxes(const CameraFrame& camera);

// Moves the bone parallel to the screen so that its point `anchor_world` (where
// the drag began, in world mm) follows the cursor from `from_ndc` to `to_ndc`,
// staying at its depth.
Pose translatedInViewPlane(const Pose& start, const Vec3& anchor_world, double from_x, double from_y, double to_x,
                           double to_y, const CameraFrame& camera);

// Moves the bone towards (positive) or away from the eye by `mm` along the view direction.
Pose translatedAlongView(const Pose& start, double mm, const CameraFrame& camera);

// Rotates the bone about `centre_world` by a trackball drag: horizontal motion
// turns it about the screen's vertical axis, vertical motion about its horizontal
// axis, `degrees_per_unit` per unit of normalised cursor motion.
Pose rotatedByDrag(const Pose& start, const Vec3& centre_world, double dx_ndc, double dy_ndc, double degrees_per_unit,
                   const CameraFrame& camera);

// Rotates the bone about `centre_world` around the world axis `axis` by `degrees`
// (right-handed).
Pose rotatedAbout(const Pose& start, const Vec3& centre_world, const Vec3& axis, double degrees);

// Window position (NDC x, y and depth z in [-1, 1]) of a world point.
Vec3 projectToNdc(const Vec3& world, const CameraFrame& camera);

}  // namespace osteon::viewer
