#include "ViewerInput.h"

#include <algorithm>
#include <map>
#include <optional>

#include <osgDB/Registry>

#include "common/Text.h"
#include "common/TextFile.h"
#include "io/LabelVolumeIO.h"
#include "mesh/MeshFileCheck.h"
#include "osgkit/NodeMeshes.h"

namespace osteon::viewer {
namespace {

// When a folder holds one bone in several formats (`osteon mesh` run twice), the
// first of these is read: OSG's own, then mesh/MeshFormats.h's, in its order
// (formats that carry the bone's colour first).
const std::vector<std::string>& meshExtensions() {
  static const std::vector<std::string> extensions = [] {
    std::vector<std::string> all = {".osgb", ".osgt", ".osg"};
    for (const mesh::MeshFileFormat& f : mesh::meshFileFormats()) all.push_back(std::string(".") + f.name);
    return all;
  }();
  return extensions;
}

size_t formatRank(const std::filesystem::path& p) {
  const auto it = std::find(meshExtensions().begin(), meshExtensions().end(), toLower(p.extension().string()));
  return static_cast<size_t>(it - meshExtensions().begin());
}

// One bone from a file of a format Osteon reads itself (osgDB has no reader for
// it): all the file's meshes as one, in the first one's colour.
Expected<TriangleMesh> boneOfOwnFormat(const std::filesystem::path& file, const mesh::MeshFileFormat& format,
                                       const std::string& name) {
  auto bytes = readTextFile(file);
  if (!bytes) return bytes.error();
  auto meshes = format.read(*bytes);
  if (!meshes) return badInput(file.string() + ": " + meshes.error().message);
  TriangleMesh bone;
  bone.name = name;
  bone.color = meshes->front().color;
  for (const TriangleMesh& m : *meshes) {
    const auto base = static_cast<uint32_t>(bone.positions.size());
    bone.positions.insert(bone.positions.end(), m.positions.begin(), m.positions.end());
    for (uint32_t i : m.indices) bone.indices.push_back(base + i);
  }
  return bone;
}

Expected<osg::ref_ptr<osg::Node>> readNode(const std::string& file, const std::string& option_string) {
  osg::ref_ptr<osgDB::Options> options = new osgDB::Options(option_string);
  osgDB::ReaderWriter::ReadResult result = osgDB::Registry::instance()->readNode(file, options.get());
  if (result.validNode()) return osg::ref_ptr<osg::Node>(result.getNode());
  if (!result.message().empty()) return badInput(result.message());
  return badInput(file + ": OpenSceneGraph has no plugin that reads it");
}

Expected<std::vector<TriangleMesh>> bonesOfFolder(const std::filesystem::path& folder,
                                                  std::vector<std::string>& warnings) {
  std::map<std::string, std::filesystem::path> files;  // bone name (file stem) → its preferred file
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::filesystem::path& p = entry.path();
    // bones.<format> is `osteon mesh`'s file of all bones together: the same bones again.
    if (!entry.is_regular_file() || formatRank(p) == meshExtensions().size() || p.stem().string() == "bones") continue;
    auto [it, inserted] = files.try_emplace(p.stem().string(), p);
    if (!inserted && formatRank(p) < formatRank(it->second)) it->second = p;
  }
  if (files.empty())
    return badInput(folder.string() + ": holds no mesh files (" + mesh::meshExtensionList() + ", .osgb, .osgt, .osg)");
  std::vector<TriangleMesh> bones;
  for (const auto& [name, file] : files) {
    // A format Osteon reads itself is checked by reading it, once. The others'
    // bytes are checked before osgDB reads them: its readers keep what they can
    // of a broken file without a word. OSG's own formats it checks itself.
    const auto format = mesh::meshFormatOf(file);
    std::optional<mesh::MeshFileFacts> facts;
    bool has_colour = false;
    TriangleMesh mesh;
    if (format && (*format)->read) {
      auto bone = boneOfOwnFormat(file, **format, name);
      if (!bone) return bone.error();
      mesh = std::move(*bone);
      has_colour = true;
      facts = mesh::MeshFileFacts{mesh.triangleCount(), mesh.positions.size()};
    } else {
      if (format) {
        auto checked = mesh::checkMeshFile(file);
        if (!checked) return checked.error();
        facts = *checked;
      }
      auto node = readNode(file.string(), "");
      if (!node) return badInput(file.string() + ": " + node.error().message);
      mesh = osgkit::meshOfNode(**node, name, &has_colour);
    }
    if (mesh.indices.empty()) return badInput(file.string() + ": holds no triangles");
    if (facts)
      if (Status s = mesh::checkReadMesh(mesh, *facts, file.string(), warnings); !s) return s.error();
    if (!has_colour) mesh.color = defaultLabelColor(bones.size());
    bones.push_back(std::move(mesh));
  }
  return bones;
}

}  // namespace

Expected<std::vector<TriangleMesh>> loadViewerBones(const std::filesystem::path& input,
                                                    const mesh::BoneMeshParams& params,
                                                    std::vector<std::string>* warnings) {
  std::vector<std::string> ignored;
  std::error_code ec;
  if (std::filesystem::is_directory(input, ec)) return bonesOfFolder(input, warnings ? *warnings : ignored);
  if (!std::filesystem::exists(input, ec)) return badInput(input.string() + ": no such file or folder");
  auto labels = io::readLabelVolume(input);
  if (!labels) return labels.error();
  auto meshed = mesh::meshBones(*labels, params);
  if (!meshed) return badInput(input.string() + ": " + meshed.error().message);
  std::vector<TriangleMesh> bones = std::move(meshed->meshes);
  if (bones.empty()) return badInput(input.string() + ": holds no bones");
  return bones;
}

}  // namespace osteon::viewer
