#pragma once
// The viewer's scene graph: one transform per bone over its coloured mesh, the
// overlap highlight (crossing triangles in red, on both bones), the selection
// highlight, and the nearest-points line with its distance in mm.

#include <optional>
#include <string>
#include <vector>

#include <osg/Geometry>
#include <osg/Group>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osgText/Text>

#include "collision/ProximityEngine.h"
#include "common/Pose.h"
#include "common/TriangleMesh.h"

namespace osteon::osgkit {

// Node masks: intersections (picking) only traverse kPickableMask.
inline constexpr unsigned kPickableMask = 0x1;
inline constexpr unsigned kOverlayMask = 0x2;
inline constexpr unsigned kHudMask = 0x4;  // the text overlay: drawn on the first screen only

// The colour overlapping triangles are drawn in: unlit, so a rendered pixel is
// exactly this red wherever one is visible.
inline const osg::Vec4 kOverlapRed(1, 0, 0, 1);
inline const osg::Vec4 kNearestLineColour(1, 1, 0, 1);

osg::Matrixd toMatrix(const Pose& pose);
Pose fromMatrix(const osg::Matrixd& matrix);  // its rotation part must be a rotation

class InteractiveBoneGraph {
 public:
  explicit InteractiveBoneGraph(const std::vector<TriangleMesh>& bones);

  osg::Group* root() const { return root_.get(); }
  size_t boneCount() const { return bones_.size(); }
  const std::string& name(size_t bone) const { return bones_[bone].name; }
  // The bone's centre of mass as segmented (LPS mm, before its pose).
  const Vec3& localCentre(size_t bone) const { return bones_[bone].centre; }
  // Its bounding sphere as placed now.
  osg::BoundingSphere bounds() const;

  void setPose(size_t bone, const Pose& pose);
  // The bone whose subgraph holds the end of this node path, if any.
  std::optional<size_t> boneOf(const osg::NodePath& path) const;
  void setSelected(std::optional<size_t> bone);
  // The bone a pointer (the stylus's ray) is over: it glows, less than the
  // selected one, so the user sees what a grab would take.
  void setHovered(std::optional<size_t> bone);
  std::optional<size_t> hovered() const { return hovered_; }
  // How strongly `bone` glows: 0 (not at all), kHoverGlow, kSelectedGlow or
  // kHighlightGlow (a scene points at it).
  float glow(size_t bone) const;
  static constexpr float kSelectedGlow = 0.35f, kHoverGlow = 0.18f, kHighlightGlow = 0.5f;
  void setHighlighted(size_t bone, bool highlighted);
  // A hidden bone is neither drawn nor picked.
  void setVisible(size_t bone, bool visible);
  bool visible(size_t bone) const;
  // Each bone's name in 3D at its centre, over whatever is in front.
  void setNamesVisible(bool visible);
  void setNamesVisible(const std::vector<bool>& named);  // bone by bone
  // The bounding sphere of these bones as placed now (every bone's when none is given).
  osg::BoundingSphere bounds(const std::vector<size_t>& bones) const;
  // The box around these bones' triangles as placed now.
  osg::BoundingBox boxOf(const std::vector<size_t>& bones) const;
  // Measured segments (world ends): a line each, its length in mm beside it.
  void showMeasurements(const std::vector<std::pair<Vec3, Vec3>>& segments);
  size_t measurementsShown() const { return measurement_labels_.size(); }
  // A 100 mm ruler with 10 mm ticks under the bones as segmented: the scene's true
  // size, readable also when the scene is magnified.
  void setRulerVisible(bool visible);
  bool rulerVisible() const;

  // The pair whose nearest-points line and distance showProximity draws, whatever
  // is selected; none: the selected bone's nearest neighbour.
  void setShownPair(std::optional<std::pair<size_t, size_t>> pair) { shown_pair_ = pair; }

  // Draws the report's overlapping triangles red on both bones and, when a bone
  // is selected, the line to its nearest neighbour with the distance.
  void showProximity(const collision::ProximityReport& report, std::optional<size_t> selected);
  // How many triangles of `bone` are drawn red now (for tests and the HUD).
  size_t highlightedTriangles(size_t bone) const;

 private:
  struct Bone {
    std::string name;
    Vec3 centre{0, 0, 0};
    osg::ref_ptr<osg::MatrixTransform> transform;
    osg::ref_ptr<osg::Material> material;
    osg::ref_ptr<osg::DrawElementsUInt> overlap;  // triangles drawn red
    osg::ref_ptr<osg::Geode> name_tag;
    osg::Vec4 colour;
    bool highlighted = false;
  };
  void showGlow();

  osg::ref_ptr<osg::Group> root_;
  std::vector<Bone> bones_;
  std::optional<size_t> selected_, hovered_;
  std::optional<std::pair<size_t, size_t>> shown_pair_;
  std::vector<bool> named_;  // whose name shows (while the bone does)
  osg::ref_ptr<osg::Geometry> nearest_line_;
  osg::ref_ptr<osgText::Text> nearest_label_;
  osg::ref_ptr<osg::Geode> nearest_node_;
  osg::ref_ptr<osg::Geode> measurement_node_, ruler_;
  std::vector<osg::ref_ptr<osgText::Text>> measurement_labels_;
  osg::ref_ptr<osg::Vec3Array> measurement_ends_;  // two per measurement
};

}  // namespace osteon::osgkit
