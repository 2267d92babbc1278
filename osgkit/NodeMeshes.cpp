#include "osgkit/NodeMeshes.h"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/NodeVisitor>
#include <osg/TriangleIndexFunctor>

namespace osteon::osgkit {
namespace {

struct TriangleCollector {
  std::vector<unsigned> indices;
  void operator()(unsigned a, unsigned b, unsigned c) {
    if (a == b || b == c || a == c) return;
    indices.insert(indices.end(), {a, b, c});
  }
};

// Welds exactly equal positions: STL and some OBJ readers give every triangle its
// own three vertices.
class VertexWelder {
 public:
  explicit VertexWelder(TriangleMesh& mesh) : mesh_(mesh) {}
  uint32_t add(const Point3f& p) {
    uint64_t h = 1469598103934665603ull;
    uint32_t bits[3];
    std::memcpy(bits, p.data(), sizeof bits);
    for (uint32_t b : bits) h = (h ^ b) * 1099511628211ull;
    auto [it, inserted] = index_.try_emplace(h, static_cast<uint32_t>(mesh_.positions.size()));
    if (inserted) {
      mesh_.positions.push_back(p);
      return it->second;
    }
    if (mesh_.positions[it->second] == p) return it->second;
    // A hash collision between different points: keep the point apart.
    mesh_.positions.push_back(p);
    return static_cast<uint32_t>(mesh_.positions.size() - 1);
  }

 private:
  TriangleMesh& mesh_;
  std::unordered_map<uint64_t, uint32_t> index_;
};

std::optional<osg::Vec4> colourOf(const osg::Geometry& geometry, const std::vector<const osg::StateSet*>& states) {
  if (const auto* colours = dynamic_cast<const osg::Vec4Array*>(geometry.getColorArray()); colours && !colours->empty())
    return (*colours)[0];
  for (auto s = states.rbegin(); s != states.rend(); ++s)
    if (const auto* m = dynamic_cast<const osg::Material*>((*s)->getAttribute(osg::StateAttribute::MATERIAL)))
      return m->getDiffuse(osg::Material::FRONT);
  return std::nullopt;
}

class TriangleGatherer : public osg::NodeVisitor {
 public:
  explicit TriangleGatherer(TriangleMesh& mesh) : NodeVisitor(TRAVERSE_ALL_CHILDREN), welder_(mesh), mesh_(mesh) {}
  std::optional<osg::Vec4> colour;

  void apply(osg::Transform& transform) override {
    osg::Matrix m = matrices_.back();
    transform.computeLocalToWorldMatrix(m, this);
    matrices_.push_back(m);
    enter(transform);
    matrices_.pop_back();
  }
  void apply(osg::Node& node) override { enter(node); }
  void apply(osg::Geometry& geometry) override {
    if (geometry.getStateSet()) states_.push_back(geometry.getStateSet());
    const auto* vertices = dynamic_cast<const osg::Vec3Array*>(geometry.getVertexArray());
    if (vertices && !vertices->empty()) {
      osg::TriangleIndexFunctor<TriangleCollector> triangles;
      geometry.accept(triangles);
      // Weld in the array's order, so a mesh without duplicates keeps its numbering.
      std::vector<bool> used(vertices->size(), false);
      for (unsigned v : triangles.indices)
        if (v < vertices->size()) used[v] = true;
      std::vector<uint32_t> welded(vertices->size(), UINT32_MAX);
      for (size_t v = 0; v < vertices->size(); ++v) {
        if (!used[v]) continue;
        const osg::Vec3 p = (*vertices)[v] * matrices_.back();
        welded[v] = welder_.add({p.x(), p.y(), p.z()});
      }
      for (size_t t = 0; t + 2 < triangles.indices.size(); t += 3) {
        const unsigned a = triangles.indices[t], b = triangles.indices[t + 1], c = triangles.indices[t + 2];
        if (std::max({a, b, c}) >= vertices->size()) continue;
        if (welded[a] == welded[b] || welded[b] == welded[c] || welded[a] == welded[c]) continue;
        mesh_.indices.insert(mesh_.indices.end(), {welded[a], welded[b], welded[c]});
      }
      if (!colour) colour = colourOf(geometry, states_);
    }
    if (geometry.getStateSet()) states_.pop_back();
  }

 private:
  void enter(osg::Node& node) {
    if (node.getStateSet()) states_.push_back(node.getStateSet());
    traverse(node);
    if (node.getStateSet()) states_.pop_back();
  }

  VertexWelder welder_;
  TriangleMesh& mesh_;
  std::vector<osg::Matrix> matrices_{osg::Matrix::identity()};
  std::vector<const osg::StateSet*> states_;
};

}  // namespace

TriangleMesh meshOfNode(const osg::Node& node, const std::string& name, bool* found_colour) {
  TriangleMesh mesh;
  mesh.name = name;
  TriangleGatherer gatherer(mesh);
  const_cast<osg::Node&>(node).accept(gatherer);  // the visitor only reads
  if (gatherer.colour) mesh.color = {gatherer.colour->r(), gatherer.colour->g(), gatherer.colour->b()};
  if (found_colour) *found_colour = gatherer.colour.has_value();
  return mesh;
}

std::vector<TriangleMesh> meshesOfBoneGraph(const osg::Node& root) {
  std::vector<TriangleMesh> meshes;
  const osg::Group* group = root.asGroup();
  if (!group) return {meshOfNode(root, root.getName())};
  for (unsigned c = 0; c < group->getNumChildren(); ++c)
    meshes.push_back(meshOfNode(*group->getChild(c), group->getChild(c)->getName()));
  return meshes;
}

}  // namespace osteon::osgkit
