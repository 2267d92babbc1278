#include "StylusInteraction.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>
#include <osg/ShapeDrawable>

#include "osgkit/BonePicking.h"

namespace osteon::viewer {
namespace {

constexpr double kRayLengthMm = 2000;

osg::ref_ptr<osg::MatrixTransform> stylusModel(osg::ref_ptr<osg::Geometry>& ray) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  // The body: 8 mm thick, 120 mm long, behind the tip (+z).
  osg::ref_ptr<osg::ShapeDrawable> body = new osg::ShapeDrawable(new osg::Cylinder(osg::Vec3(0, 0, 60), 4, 120));
  body->setColor(osg::Vec4(0.85f, 0.85f, 0.9f, 1));
  geode->addDrawable(body);
  ray = new osg::Geometry;
  ray->setDataVariance(osg::Object::DYNAMIC);  // its length follows what it points at
  auto ends = new osg::Vec3Array(2);
  (*ends)[1].set(0, 0, -static_cast<float>(kRayLengthMm));
  ray->setVertexArray(ends);
  auto colour = new osg::Vec4Array(1);
  (*colour)[0].set(0.3f, 0.9f, 1, 1);
  ray->setColorArray(colour, osg::Array::BIND_OVERALL);
  ray->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 2));
  ray->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  ray->getOrCreateStateSet()->setAttributeAndModes(new osg::LineWidth(2));
  geode->addDrawable(ray);
  osg::ref_ptr<osg::MatrixTransform> cursor = new osg::MatrixTransform;
  cursor->setName("stylus");
  cursor->addChild(geode);
  cursor->setNodeMask(0);  // shown once a stylus is tracked
  return cursor;
}

}  // namespace

StylusInteraction::StylusInteraction(osgkit::InteractiveBoneGraph& graph, editing::BoneEditor& editor)
    : graph_(graph), editor_(editor), cursor_(stylusModel(ray_)) {}

void StylusInteraction::update(const device::DeviceState& state, const osg::Matrixd& display_to_world) {
  const bool tracked = state.connected && state.stylus;
  cursor_->setNodeMask(tracked ? osgkit::kOverlayMask : 0u);
  if (!tracked) {
    graph_.setHovered(std::nullopt);
    return;  // a lost stylus holds whatever it holds until it returns
  }
  const osg::Matrixd stylus = osgkit::toMatrix(*state.stylus) * display_to_world;
  cursor_->setMatrix(stylus);
  const osg::Vec3d tip = stylus.getTrans();
  const osg::Vec3d end = tip + osg::Matrixd::transform3x3(osg::Vec3d(0, 0, -1), stylus) * kRayLengthMm;
  const auto pick = grabbed_
                        ? std::nullopt
                        : osgkit::pickAlongSegment(graph_, {tip.x(), tip.y(), tip.z()}, {end.x(), end.y(), end.z()});
  graph_.setHovered(pick ? std::optional<size_t>(pick->bone) : std::nullopt);
  if (!grabbed_) {
    auto& ends = static_cast<osg::Vec3Array&>(*ray_->getVertexArray());
    const double length =
        pick ? (osg::Vec3d(pick->point_world[0], pick->point_world[1], pick->point_world[2]) - tip).length()
             : kRayLengthMm;
    ends[1].set(0, 0, -static_cast<float>(length));
    ends.dirty();
    ray_->dirtyBound();
  }

  const bool small_down = state.small_button;
  if (small_down && !small_was_down_) editor_.selectNext();
  small_was_down_ = small_down;

  const bool big_held = state.big_button >= device::kBigButtonHeld;
  if (big_held && !big_was_held_) {
    if (pick) {
      grabbed_ = pick->bone;
      grab_offset_ = osgkit::toMatrix(editor_.pose(pick->bone)) * osg::Matrixd::inverse(stylus);
      editor_.beginMove(pick->bone);
      editor_.select(pick->bone);
    }
  } else if (big_held && grabbed_) {
    editor_.updateMove(osgkit::fromMatrix(grab_offset_ * stylus));
  } else if (!big_held && grabbed_) {
    editor_.finishMove();
    grabbed_.reset();
  }
  big_was_held_ = big_held;
}

}  // namespace osteon::viewer
