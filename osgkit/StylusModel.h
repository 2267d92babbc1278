#pragma once
// The 3D cursor of a tracked stylus, as the viewer and the studio's stereo view
// draw it: a pale body behind the tip and a ray ahead of it, along the stylus's
// own −z axis. Hidden until its owner shows it (a stylus is tracked).

#include <osg/Geometry>
#include <osg/MatrixTransform>

namespace osteon::osgkit {

struct StylusModel {
  osg::ref_ptr<osg::MatrixTransform> cursor;  // place it with the stylus's matrix (display → world applied)
  osg::ref_ptr<osg::Geometry> ray;            // from the tip (0, 0, 0) to (0, 0, −length)
};

StylusModel makeStylusModel(double ray_length_mm);
// The ray's far end at `length_mm` ahead of the tip.
void setRayLength(osg::Geometry& ray, double length_mm);

}  // namespace osteon::osgkit
