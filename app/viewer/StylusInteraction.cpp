#include "StylusInteraction.h"

#include "osgkit/StylusModel.h"

namespace osteon::viewer {
namespace {

constexpr double kRayLengthMm = 2000;

}  // namespace

StylusInteraction::StylusInteraction(osgkit::InteractiveBoneGraph& graph, editing::BoneEditor& editor)
    : graph_(graph), editor_(editor) {
  osgkit::StylusModel model = osgkit::makeStylusModel(kRayLengthMm);
  cursor_ = model.cursor;
  ray_ = model.ray;
}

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
    osgkit::setRayLength(
        *ray_, pick ? (osg::Vec3d(pick->point_world[0], pick->point_world[1], pick->point_world[2]) - tip).length()
                    : kRayLengthMm);
  }

  const bool small_down = state.small_button;
  if (small_down && !small_was_down_) editor_.selectNext();
  small_was_down_ = small_down;

  const bool big_held = state.big_button >= device::kBigButtonHeld;
  if (big_held && !big_was_held_) {
    if (pick && !(press_handler_ && press_handler_(*pick))) {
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
