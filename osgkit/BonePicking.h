#pragma once
// Picking: the bone under the cursor, by a ray from the eye through it
// (osgUtil's line-segment intersector over the pickable bone nodes).

#include <optional>

#include <osg/Camera>

#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::osgkit {

struct Pick {
  size_t bone = 0;
  Vec3 point_world{0, 0, 0};  // where the ray first meets the bone, LPS mm
};

// The nearest bone the segment from `from` to `to` (world, mm) meets, if any.
std::optional<Pick> pickAlongSegment(const InteractiveBoneGraph& scene, const Vec3& from, const Vec3& to);

// Through `camera`'s view and projection; x, y are normalised device
// coordinates. The nearest bone hit, if any.
std::optional<Pick> pickBone(osg::Camera& camera, const InteractiveBoneGraph& scene, double x_ndc, double y_ndc);

}  // namespace osteon::osgkit
