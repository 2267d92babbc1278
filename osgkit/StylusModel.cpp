#include "osgkit/StylusModel.h"

#include <osg/Geode>
#include <osg/LineWidth>
#include <osg/ShapeDrawable>

namespace osteon::osgkit {

StylusModel makeStylusModel(double ray_length_mm) {
  StylusModel model;
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  // The body: 8 mm thick, 120 mm long, behind the tip (+z).
  osg::ref_ptr<osg::ShapeDrawable> body = new osg::ShapeDrawable(new osg::Cylinder(osg::Vec3(0, 0, 60), 4, 120));
  body->setColor(osg::Vec4(0.85f, 0.85f, 0.9f, 1));
  geode->addDrawable(body);
  model.ray = new osg::Geometry;
  model.ray->setDataVariance(osg::Object::DYNAMIC);  // its length follows what it points at
  model.ray->setVertexArray(new osg::Vec3Array(2));
  setRayLength(*model.ray, ray_length_mm);
  auto colour = new osg::Vec4Array(1);
  (*colour)[0].set(0.3f, 0.9f, 1, 1);
  model.ray->setColorArray(colour, osg::Array::BIND_OVERALL);
  model.ray->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 2));
  model.ray->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  model.ray->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(2));
  geode->addDrawable(model.ray);
  model.cursor = new osg::MatrixTransform;
  model.cursor->setName("stylus");
  model.cursor->addChild(geode);
  model.cursor->setNodeMask(0);
  return model;
}

void setRayLength(osg::Geometry& ray, double length_mm) {
  auto& ends = static_cast<osg::Vec3Array&>(*ray.getVertexArray());
  ends[1].set(0, 0, -static_cast<float>(length_mm));
  ends.dirty();
  ray.dirtyBound();
}

}  // namespace osteon::osgkit
