#include "ViewerInput.h"

#include <algorithm>
#include <map>
#include <optional>

#include <osgDB/Registry>

#include "common/Text.h"
#include "io/LabelVolumeIO.h"
#include "mesh/MeshFileCheck.h"
#include "osgkit/NodeMeshes.h"

namespace osteon::viewer {
namespace {

// When a folder holds one bone in several formats (`osteon mesh` run twice), the
// first of these is read: formats that carry the bone's colour first.
const std::vector<std::string> kMeshExtensions = {".osgb", ".osgt", ".osg", ".ply", ".obj", ".stl"};

size_t formatRank(const std::filesystem::path& p) {
  const auto it = std::find(kMeshExtensions.begin(), kMeshExtensions.end(), toLower(p.extension().string()));
  return static_cast<size_t>(it - kMeshExtensions.begin());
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
    if (!entry.is_regular_file() || formatRank(p) == kMeshExtensions.size() || p.stem().string() == "bones") continue;
    auto [it, inserted] = files.try_emplace(p.stem().string(), p);
    if (!inserted && formatRank(p) < formatRank(it->second)) it->second = p;
  }
  if (files.empty())
    return badInput(folder.string() + ": holds no mesh files (.stl, .obj, .ply, .osgb, .osgt, .osg)");
  std::vector<TriangleMesh> bones;
  for (const auto& [name, file] : files) {
    // STL, OBJ and PLY are checked before osgDB reads them: its readers keep what
    // they can of a broken file without a word. OSG's own formats it checks itself.
    std::optional<mesh::MeshFileFacts> facts;
    if (mesh::meshFormatOf(file)) {
      auto checked = mesh::checkMeshFile(file);
      if (!checked) return checked.error();
      facts = *checked;
    }
    auto node = readNode(file.string(), "");
    if (!node) return badInput(file.string() + ": " + node.error().message);
    bool has_colour = false;
    TriangleMesh mesh = osgkit::meshOfNode(**node, name, &has_colour);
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
