#include "osgkit/BoneGraphFollower.h"

#include <cassert>

namespace osteon::osgkit {

std::vector<editing::EditedBone> editedBones(const InteractiveBoneGraph& graph) {
  std::vector<editing::EditedBone> bones;
  for (size_t b = 0; b < graph.boneCount(); ++b) bones.push_back({graph.name(b), graph.localCentre(b)});
  return bones;
}

BoneGraphFollower::BoneGraphFollower(editing::BoneEditor& editor, InteractiveBoneGraph& graph)
    : editor_(editor), graph_(graph) {
  assert(editor.boneCount() == graph.boneCount());
  for (size_t b = 0; b < editor.boneCount(); ++b) graph_.setPose(b, editor.pose(b));
  graph_.setSelected(editor.selected());
  editor_.addObserver(*this);
}

BoneGraphFollower::~BoneGraphFollower() { editor_.removeObserver(*this); }

void BoneGraphFollower::posesChanged(const std::vector<size_t>& bones) {
  for (size_t b : bones) graph_.setPose(b, editor_.pose(b));
}

void BoneGraphFollower::selectionChanged(std::optional<size_t> bone) { graph_.setSelected(bone); }

}  // namespace osteon::osgkit
