#include "BoneScene.h"

#include <sstream>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Material>
#include <osgDB/WriteFile>

#include "common/AtomicFile.h"
#include "common/Text.h"

namespace osteon::osgbridge {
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
  geometry->addPrimitiveSet(new osg::DrawElementsUInt(GL_TRIANGLES, static_cast<unsigned>(mesh.indices.size()),
                                                      mesh.indices.data()));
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

Expected<mesh::SmoothingMethod> smoothingMethod(const std::string& name) {
  if (name == "taubin") return mesh::SmoothingMethod::Taubin;
  if (name == "laplacian") return mesh::SmoothingMethod::Laplacian;
  if (name == "none") return mesh::SmoothingMethod::None;
  return badInput("option smooth: unknown method '" + name + "' (taubin, laplacian or none)");
}

Expected<double> number(const std::string& key, const std::string& text) {
  const auto v = parseNumbers(text, ',');
  if (!v || v->size() != 1) return badInput("option " + key + ": '" + text + "' is not a number");
  return v->front();
}

}  // namespace

osg::ref_ptr<osg::Group> makeBoneScene(const std::vector<TriangleMesh>& meshes) {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->setName("bones");
  for (const TriangleMesh& m : meshes) root->addChild(boneNode(m));
  return root;
}

Expected<mesh::BoneMeshParams> parseBoneOptions(const std::string& options) {
  mesh::BoneMeshParams p;
  std::istringstream words(options);
  for (std::string word; words >> word;) {
    const size_t eq = word.find('=');
    if (eq == std::string::npos) return badInput("option '" + word + "': expected KEY=VALUE");
    const std::string key = word.substr(0, eq), value = word.substr(eq + 1);
    if (key == "smooth") {
      const size_t colon = value.find(':');
      auto method = smoothingMethod(value.substr(0, colon));
      if (!method) return method.error();
      p.smoothing.method = *method;
      if (colon != std::string::npos) {
        auto n = number(key, value.substr(colon + 1));
        if (!n) return n.error();
        p.smoothing.iterations = static_cast<int>(*n);
      }
    } else if (key == "simplify") {
      auto r = number(key, value);
      if (!r) return r.error();
      p.simplification.target_ratio = *r;
    } else if (key == "simplify_error") {
      auto e = number(key, value);
      if (!e) return e.error();
      p.simplification.max_error_mm = *e;
    } else if (key == "labels") {
      std::istringstream names(value);
      for (std::string name; std::getline(names, name, ',');)
        if (!name.empty()) p.labels.push_back(name);
    } else {
      return badInput("unknown option '" + key + "' (smooth, simplify, simplify_error, labels)");
    }
  }
  if (Status s = mesh::validate(p); !s) return s.error();
  return p;
}

std::string formatBoneOptions(const mesh::BoneMeshParams& params) {
  std::string options = "smooth=" + std::string(mesh::toString(params.smoothing.method)) + ":" +
                        std::to_string(params.smoothing.iterations) +
                        " simplify=" + formatNumber(params.simplification.target_ratio);
  if (params.simplification.max_error_mm > 0)
    options += " simplify_error=" + formatNumber(params.simplification.max_error_mm);
  if (!params.labels.empty()) {
    options += " labels=";
    for (size_t n = 0; n < params.labels.size(); ++n) options += (n ? "," : "") + params.labels[n];
  }
  return options;
}

std::vector<std::pair<std::string, std::string>> boneOptionHelp() {
  return {{"smooth=<taubin|laplacian|none>[:N]", "mesh smoothing and its iterations (default taubin:20)"},
          {"simplify=<ratio>", "keep this fraction of the triangles, (0, 1] (default 0.2)"},
          {"simplify_error=<mm>", "largest deviation simplification may cause (default: no limit)"},
          {"labels=<name,name,...>", "only these bones (default: all)"}};
}

Status writeOsgScene(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path) {
  if (Status s = prepareOutputFolder(path); !s) return s;
  AtomicOutput output(path);
  osg::ref_ptr<osg::Group> scene = makeBoneScene(meshes);
  if (!osgDB::writeNodeFile(*scene, output.tempPath().string()))
    return badInput(path.string() + ": OpenSceneGraph could not write this format");
  return output.commit();
}

}  // namespace osteon::osgbridge
