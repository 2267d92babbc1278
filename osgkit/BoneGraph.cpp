#include "osgkit/BoneGraph.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osgDB/WriteFile>

#include "common/AtomicFile.h"

namespace osteon::osgkit {
namespace {

osg::ref_ptr<osg::Geode> boneNode(const TriangleMesh& mesh) {
  auto vertices = new osg::Vec3Array(static_cast<unsigned>(mesh.positions.size()));
  auto normals = new osg::Vec3Array(static_cast<unsigned>(mesh.positions.size()));
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    (*vertices)[v].set(mesh.positions[v][0], mesh.positions[v][1], mesh.positions[v][2]);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const osg::Vec3 &a = (*vertices)[mesh.indices[t]], &b = (*vertices)[mesh.indices[t + 1]],
                    &c = (*vertices)[mesh.indices[t + 2]];
    const osg::Vec3 n = (b - a) ^ (c - a);  // area-weighted
    for (int e = 0; e < 3; ++e) (*normals)[mesh.indices[t + e]] += n;
  }
  for (osg::Vec3& n : *normals) n.normalize();
  const osg::Vec4 colour(static_cast<float>(mesh.color[0]), static_cast<float>(mesh.color[1]),
                         static_cast<float>(mesh.color[2]), 1.0f);
  auto colours = new osg::Vec4Array(1);
  (*colours)[0] = colour;

  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setName(mesh.name);
  geometry->setVertexArray(vertices);
  geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
  geometry->setColorArray(colours, osg::Array::BIND_OVERALL);
  geometry->addPrimitiveSet(
      new osg::DrawElementsUInt(GL_TRIANGLES, static_cast<unsigned>(mesh.indices.size()), mesh.indices.data()));
  geometry->setUseVertexBufferObjects(true);

  osg::ref_ptr<osg::Material> material = new osg::Material;
  material->setDiffuse(osg::Material::FRONT_AND_BACK, colour);
  material->setAmbient(osg::Material::FRONT_AND_BACK, colour * 0.3f);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->setName(mesh.name);
  geode->addDrawable(geometry);
  geode->getOrCreateStateSet()->setAttributeAndModes(material);
  return geode;
}

}  // namespace

osg::ref_ptr<osg::Group> makeBoneGraph(const std::vector<TriangleMesh>& meshes) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->setName("bones");
  for (const TriangleMesh& m : meshes) root->addChild(boneNode(m));
  return root;
}

Status writeOsgFile(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path) {
  if (Status s = prepareOutputFolder(path); !s) return s;
  AtomicOutput output(path);
  osg::ref_ptr<osg::Group> scene = makeBoneGraph(meshes);
  if (!osgDB::writeNodeFile(*scene, output.tempPath().string()))
    return badInput(path.string() + ": OpenSceneGraph could not write this format");
  return output.commit();
}

}  // namespace osteon::osgkit
