#pragma once
// Keeps an interactive bone graph showing what an editor holds: each bone's
// pose and the selection highlight, whoever changes them (the mouse, the stylus,
// a scene script).

#include <vector>

#include "editing/BoneEditor.h"
#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::osgkit {

// The editor's bones for a graph: its names, and its bones' centres to turn about.
std::vector<editing::EditedBone> editedBones(const InteractiveBoneGraph& graph);

class BoneGraphFollower : public editing::EditorObserver {
 public:
  // Shows the editor's state at once, then follows it until destroyed. Both
  // must outlive the follower; the editor's bones are the graph's, in order.
  BoneGraphFollower(editing::BoneEditor& editor, InteractiveBoneGraph& graph);
  ~BoneGraphFollower() override;
  BoneGraphFollower(const BoneGraphFollower&) = delete;
  BoneGraphFollower& operator=(const BoneGraphFollower&) = delete;

  void posesChanged(const std::vector<size_t>& bones) override;
  void selectionChanged(std::optional<size_t> bone) override;

 private:
  editing::BoneEditor& editor_;
  InteractiveBoneGraph& graph_;
};

}  // namespace osteon::osgkit
