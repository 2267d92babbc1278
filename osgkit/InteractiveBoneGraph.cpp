#include "osgkit/InteractiveBoneGraph.h"

#include <algorithm>
#include <cstdio>

#include <osg/ComputeBoundsVisitor>
#include <osg/Geode>
#include <osg/LineWidth>

#include "osgkit/BoneGraph.h"
#include "osgkit/ViewerFont.h"

namespace osteon::osgkit {
namespace {

Vec3 centroid(const TriangleMesh& mesh) {
  // Area-weighted triangle centres: independent of how vertices are spread.
  Vec3 sum{0, 0, 0};
  double area_sum = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Point3f &a = mesh.positions[mesh.indices[t]], &b = mesh.positions[mesh.indices[t + 1]],
                  &c = mesh.positions[mesh.indices[t + 2]];
    const Vec3 pa{a[0], a[1], a[2]}, pb{b[0], b[1], b[2]}, pc{c[0], c[1], c[2]};
    const double area = 0.5 * norm(cross(pb - pa, pc - pa));
    sum = sum + (area / 3.0) * (pa + pb + pc);
    area_sum += area;
  }
  return area_sum > 0 ? (1.0 / area_sum) * sum : sum;
}

// An unlit geometry over the bone's own vertices, drawn after all bones without
// the depth test: crossing triangles lie mostly inside the other bone, and the
// contact must show wherever it is, also behind a bone.
osg::ref_ptr<osg::Geometry> overlapGeometry(const osg::Geometry& bone, osg::DrawElementsUInt* triangles) {
  osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
  g->setVertexArray(const_cast<osg::Array*>(bone.getVertexArray()));
  auto colour = new osg::Vec4Array(1);
  (*colour)[0] = kOverlapRed;
  g->setColorArray(colour, osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(triangles);
  g->setDataVariance(osg::Object::DYNAMIC);
  g->setUseVertexBufferObjects(true);
  osg::StateSet* state = g->getOrCreateStateSet();
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  state->setRenderBinDetails(10, "RenderBin");
  return g;
}

osg::Vec3 toOsg(const Vec3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

// The bone's name at its centre: facing the viewer, drawn last without the depth
// test, never picked. Hidden until names are asked for.
osg::ref_ptr<osg::Geode> nameTag(const std::string& name, const Vec3& centre) {
  osg::ref_ptr<osgText::Text> text = makeText(18, osg::Vec4(1, 1, 1, 1));
  text->setText(name);
  text->setAxisAlignment(osgText::Text::SCREEN);
  text->setCharacterSizeMode(osgText::Text::SCREEN_COORDS);
  text->setAlignment(osgText::Text::CENTER_CENTER);
  text->setBackdropType(osgText::Text::OUTLINE);
  text->setPosition(toOsg(centre));
  osg::ref_ptr<osg::Geode> tag = new osg::Geode;
  tag->addDrawable(text);
  osg::StateSet* state = tag->getOrCreateStateSet();
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  state->setRenderBinDetails(101, "RenderBin");
  // A screen-sized text has no bound before its first draw: never culled, it gets one.
  tag->setCullingActive(false);
  text->setCullingActive(false);
  tag->setNodeMask(0);
  return tag;
}

const osg::Vec4 kMeasurementColour(0.3f, 1, 1, 1);

// Lines and text over everything, unlit, never picked: the nearest-points line's look.
void overlayState(osg::Node& node, int bin) {
  osg::StateSet* state = node.getOrCreateStateSet();
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setAttributeAndModes(new osg::LineWidth(2.5f));
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  state->setRenderBinDetails(bin, "RenderBin");
}

// 100 mm along x under the bones (LPS: z is up), its middle below their middle;
// a tick every 10 mm, longer at 0, 50 and 100.
osg::ref_ptr<osg::Geode> makeRuler(const std::vector<TriangleMesh>& bones) {
  osg::BoundingBox box;
  for (const TriangleMesh& m : bones)
    for (const Point3f& p : m.positions) box.expandBy(p[0], p[1], p[2]);
  const float x0 = box.center().x() - 50, y = box.center().y(), z = box.zMin() - 12;
  osg::ref_ptr<osg::Vec3Array> ends = new osg::Vec3Array;
  ends->push_back({x0, y, z});
  ends->push_back({x0 + 100, y, z});
  for (int mm = 0; mm <= 100; mm += 10) {
    const float tick = mm % 50 == 0 ? 6.0f : 3.0f;
    ends->push_back({x0 + mm, y, z});
    ends->push_back({x0 + mm, y, z + tick});
  }
  osg::ref_ptr<osg::Geometry> lines = new osg::Geometry;
  lines->setVertexArray(ends);
  auto colour = new osg::Vec4Array(1);
  (*colour)[0] = osg::Vec4(1, 1, 1, 1);
  lines->setColorArray(colour, osg::Array::BIND_OVERALL);
  lines->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<int>(ends->size())));
  osg::ref_ptr<osgText::Text> label = makeText(16, osg::Vec4(1, 1, 1, 1));
  label->setText("100 mm");
  label->setAxisAlignment(osgText::Text::SCREEN);
  label->setAlignment(osgText::Text::CENTER_TOP);
  label->setPosition({x0 + 50, y, z - 2});
  label->setCullingActive(false);
  osg::ref_ptr<osg::Geode> ruler = new osg::Geode;
  ruler->addDrawable(lines);
  ruler->addDrawable(label);
  overlayState(*ruler, 99);
  ruler->setNodeMask(0);
  return ruler;
}

}  // namespace

osg::Matrixd toMatrix(const Pose& pose) {
  const Mat3& r = pose.rotation;
  const Vec3& t = pose.translation_mm;
  // OSG multiplies row vectors: the rotation goes in transposed.
  return osg::Matrixd(r[0][0], r[1][0], r[2][0], 0, r[0][1], r[1][1], r[2][1], 0, r[0][2], r[1][2], r[2][2], 0, t[0],
                      t[1], t[2], 1);
}

Pose fromMatrix(const osg::Matrixd& m) {
  Pose pose;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) pose.rotation[r][c] = m(c, r);
  pose.translation_mm = {m(3, 0), m(3, 1), m(3, 2)};
  return pose;
}

InteractiveBoneGraph::InteractiveBoneGraph(const std::vector<TriangleMesh>& bones) : root_(new osg::Group) {
  root_->setName("osteon-view");
  osg::ref_ptr<osg::Group> plain = makeBoneGraph(bones);
  for (size_t n = 0; n < bones.size(); ++n) {
    Bone bone;
    bone.name = bones[n].name;
    bone.centre = centroid(bones[n]);
    osg::Geode* geode = plain->getChild(static_cast<unsigned>(n))->asGeode();
    bone.material = static_cast<osg::Material*>(geode->getStateSet()->getAttribute(osg::StateAttribute::MATERIAL));
    bone.colour = bone.material->getDiffuse(osg::Material::FRONT);
    bone.overlap = new osg::DrawElementsUInt(GL_TRIANGLES);
    geode->addDrawable(overlapGeometry(*geode->getDrawable(0)->asGeometry(), bone.overlap.get()));
    bone.transform = new osg::MatrixTransform;
    bone.transform->setName(bone.name);
    bone.transform->setNodeMask(kPickableMask);
    bone.transform->addChild(geode);
    bone.name_tag = nameTag(bone.name, bone.centre);
    root_->addChild(bone.transform);
    root_->addChild(bone.name_tag);
    bones_.push_back(std::move(bone));
  }

  nearest_line_ = new osg::Geometry;
  nearest_line_->setVertexArray(new osg::Vec3Array(2));
  auto colour = new osg::Vec4Array(1);
  (*colour)[0] = kNearestLineColour;
  nearest_line_->setColorArray(colour, osg::Array::BIND_OVERALL);
  nearest_line_->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, 2));
  nearest_line_->setDataVariance(osg::Object::DYNAMIC);
  nearest_line_->setUseDisplayList(false);
  nearest_label_ = makeText(20, kNearestLineColour);
  nearest_label_->setAxisAlignment(osgText::Text::SCREEN);
  nearest_label_->setAlignment(osgText::Text::LEFT_BOTTOM);
  nearest_node_ = new osg::Geode;
  nearest_node_->addDrawable(nearest_line_);
  nearest_node_->addDrawable(nearest_label_);
  nearest_node_->setNodeMask(0);  // hidden until a bone is selected
  osg::StateSet* state = nearest_node_->getOrCreateStateSet();
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  state->setAttributeAndModes(new osg::LineWidth(2.5f));
  // Always in sight: drawn last, over the bones between it and the eye.
  state->setMode(GL_DEPTH_TEST, osg::StateAttribute::OFF);
  state->setRenderBinDetails(100, "RenderBin");
  root_->addChild(nearest_node_);
  measurement_node_ = new osg::Geode;
  measurement_node_->setNodeMask(kOverlayMask);
  measurement_node_->setCullingActive(false);
  overlayState(*measurement_node_, 100);
  root_->addChild(measurement_node_);
  ruler_ = makeRuler(bones);
  root_->addChild(ruler_);
}

void InteractiveBoneGraph::showMeasurements(const std::vector<std::pair<Vec3, Vec3>>& segments) {
  // As many as shown (the bones moved): the lines and labels moved in place, as
  // each frame of a drag does; otherwise made anew.
  if (segments.empty()) {
    measurement_node_->removeDrawables(0, measurement_node_->getNumDrawables());
    measurement_labels_.clear();
    measurement_ends_ = nullptr;
    return;
  }
  if (segments.size() != measurement_labels_.size()) {
    measurement_node_->removeDrawables(0, measurement_node_->getNumDrawables());
    measurement_labels_.clear();
    for (size_t s = 0; s < segments.size(); ++s) {
      osg::ref_ptr<osgText::Text> label = makeText(18, kMeasurementColour);
      label->setAxisAlignment(osgText::Text::SCREEN);
      label->setAlignment(osgText::Text::LEFT_BOTTOM);
      label->setCullingActive(false);
      measurement_node_->addDrawable(label);
      measurement_labels_.push_back(label);
    }
    measurement_ends_ = new osg::Vec3Array(static_cast<unsigned>(2 * segments.size()));
    osg::ref_ptr<osg::Geometry> lines = new osg::Geometry;
    lines->setVertexArray(measurement_ends_);
    auto colour = new osg::Vec4Array(1);
    (*colour)[0] = kMeasurementColour;
    lines->setColorArray(colour, osg::Array::BIND_OVERALL);
    lines->addPrimitiveSet(new osg::DrawArrays(GL_LINES, 0, static_cast<int>(measurement_ends_->size())));
    measurement_node_->addDrawable(lines);
  }
  for (size_t s = 0; s < segments.size(); ++s) {
    const auto& [a, b] = segments[s];
    (*measurement_ends_)[2 * s] = toOsg(a);
    (*measurement_ends_)[2 * s + 1] = toOsg(b);
    char text[64];
    std::snprintf(text, sizeof text, " %.2f mm", norm(b - a));
    measurement_labels_[s]->setText(text);
    measurement_labels_[s]->setPosition(toOsg(0.5 * (a + b)));
  }
  measurement_ends_->dirty();
  measurement_node_->getDrawable(measurement_node_->getNumDrawables() - 1)->dirtyBound();
}

void InteractiveBoneGraph::setRulerVisible(bool visible) { ruler_->setNodeMask(visible ? kOverlayMask : 0u); }

bool InteractiveBoneGraph::rulerVisible() const { return ruler_->getNodeMask() != 0; }

osg::BoundingSphere InteractiveBoneGraph::bounds() const {
  osg::BoundingSphere sphere;
  for (const Bone& b : bones_) sphere.expandBy(b.transform->getBound());
  return sphere;
}

osg::BoundingBox InteractiveBoneGraph::boxOf(const std::vector<size_t>& bones) const {
  osg::BoundingBox box;
  for (size_t b : bones) {
    osg::ComputeBoundsVisitor visitor;
    bones_.at(b).transform->accept(visitor);
    box.expandBy(visitor.getBoundingBox());
  }
  return box;
}

osg::BoundingSphere InteractiveBoneGraph::bounds(const std::vector<size_t>& bones) const {
  if (bones.empty()) return bounds();
  osg::BoundingSphere sphere;
  for (size_t b : bones) sphere.expandBy(bones_.at(b).transform->getBound());
  return sphere;
}

void InteractiveBoneGraph::setPose(size_t bone, const Pose& pose) {
  Bone& b = bones_.at(bone);
  b.transform->setMatrix(toMatrix(pose));
  static_cast<osgText::Text*>(b.name_tag->getDrawable(0))->setPosition(toOsg(pose.apply(b.centre)));
}

std::optional<size_t> InteractiveBoneGraph::boneOf(const osg::NodePath& path) const {
  for (auto node = path.rbegin(); node != path.rend(); ++node)
    for (size_t b = 0; b < bones_.size(); ++b)
      if (*node == bones_[b].transform.get()) return b;
  return std::nullopt;
}

void InteractiveBoneGraph::setSelected(std::optional<size_t> bone) {
  selected_ = bone;
  showGlow();
}

void InteractiveBoneGraph::setHovered(std::optional<size_t> bone) {
  if (bone == hovered_) return;
  hovered_ = bone;
  showGlow();
}

float InteractiveBoneGraph::glow(size_t bone) const {
  return bones_[bone].highlighted ? kHighlightGlow
         : selected_ == bone      ? kSelectedGlow
         : hovered_ == bone       ? kHoverGlow
                                  : 0.0f;
}

void InteractiveBoneGraph::setHighlighted(size_t bone, bool highlighted) {
  bones_.at(bone).highlighted = highlighted;
  showGlow();
}

void InteractiveBoneGraph::setVisible(size_t bone, bool visible) {
  bones_.at(bone).transform->setNodeMask(visible ? kPickableMask : 0u);
  bones_.at(bone).name_tag->setNodeMask(visible && bone < named_.size() && named_[bone] ? kOverlayMask : 0u);
}

bool InteractiveBoneGraph::visible(size_t bone) const { return bones_.at(bone).transform->getNodeMask() != 0; }

void InteractiveBoneGraph::setNamesVisible(bool visible) { setNamesVisible(std::vector<bool>(bones_.size(), visible)); }

void InteractiveBoneGraph::setNamesVisible(const std::vector<bool>& named) {
  named_ = named;
  named_.resize(bones_.size(), false);
  for (size_t b = 0; b < bones_.size(); ++b)
    bones_[b].name_tag->setNodeMask(named_[b] && bones_[b].transform->getNodeMask() ? kOverlayMask : 0u);
}

void InteractiveBoneGraph::showGlow() {
  // A bone glows in its own colour: brighter, still recognisable.
  for (size_t b = 0; b < bones_.size(); ++b) {
    const float g = glow(b);
    bones_[b].material->setEmission(osg::Material::FRONT_AND_BACK,
                                    g > 0 ? bones_[b].colour * g : osg::Vec4(0, 0, 0, 1));
  }
}

size_t InteractiveBoneGraph::highlightedTriangles(size_t bone) const { return bones_.at(bone).overlap->size() / 3; }

void InteractiveBoneGraph::showProximity(const collision::ProximityReport& report, std::optional<size_t> selected) {
  std::vector<std::vector<uint32_t>> red(bones_.size());
  for (const collision::PairProximity& pair : report.pairs)
    for (const auto& [ta, tb] : pair.overlapping_triangles) {
      red[pair.a].push_back(ta);
      red[pair.b].push_back(tb);
    }
  for (size_t b = 0; b < bones_.size(); ++b) {
    std::sort(red[b].begin(), red[b].end());
    red[b].erase(std::unique(red[b].begin(), red[b].end()), red[b].end());
    const osg::Geometry* mesh = bones_[b].transform->getChild(0)->asGeode()->getDrawable(0)->asGeometry();
    const auto* all = static_cast<const osg::DrawElementsUInt*>(mesh->getPrimitiveSet(0));
    osg::DrawElementsUInt& overlap = *bones_[b].overlap;
    overlap.clear();
    for (uint32_t t : red[b])
      for (int e = 0; e < 3; ++e) overlap.push_back((*all)[3 * t + static_cast<unsigned>(e)]);
    overlap.dirty();
    bones_[b].transform->getChild(0)->asGeode()->getDrawable(1)->dirtyBound();
  }

  const collision::PairProximity* nearest = nullptr;
  if (shown_pair_) {
    const auto [a, b] = std::minmax(shown_pair_->first, shown_pair_->second);
    for (const collision::PairProximity& pair : report.pairs)
      if (pair.a == a && pair.b == b) nearest = &pair;
    selected = a;
  } else if (selected) {
    for (const collision::PairProximity& pair : report.pairs)
      if ((pair.a == *selected || pair.b == *selected) && (!nearest || pair.distance_mm < nearest->distance_mm))
        nearest = &pair;
  }
  nearest_node_->setNodeMask(nearest ? kOverlayMask : 0);
  if (!nearest) return;
  auto* ends = static_cast<osg::Vec3Array*>(nearest_line_->getVertexArray());
  (*ends)[0].set(nearest->nearest_a[0], nearest->nearest_a[1], nearest->nearest_a[2]);
  (*ends)[1].set(nearest->nearest_b[0], nearest->nearest_b[1], nearest->nearest_b[2]);
  ends->dirty();
  nearest_line_->dirtyBound();
  const size_t other = nearest->a == *selected ? nearest->b : nearest->a;
  char text[160];
  if (nearest->overlapping())
    std::snprintf(text, sizeof text, " %s: %.2f mm into %s", bones_[*selected].name.c_str(), nearest->penetration_mm,
                  bones_[other].name.c_str());
  else
    std::snprintf(text, sizeof text, " %.2f mm to %s", nearest->distance_mm, bones_[other].name.c_str());
  nearest_label_->setText(text);
  nearest_label_->setPosition(((*ends)[0] + (*ends)[1]) * 0.5f);
}

}  // namespace osteon::osgkit
