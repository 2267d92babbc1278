#include "mesh/MeshFormats.h"

#include "common/Text.h"

namespace osteon::mesh {
namespace detail {
extern const MeshFileFormat kGlbFile, kPlyFile, kObjFile, kStlFile;  // detail/*File.cpp
}

const std::vector<MeshFileFormat>& meshFileFormats() {
  static const std::vector<MeshFileFormat> formats = {detail::kGlbFile, detail::kPlyFile, detail::kObjFile,
                                                      detail::kStlFile};
  return formats;
}

const MeshFileFormat* meshFormatNamed(std::string_view name) {
  for (const MeshFileFormat& f : meshFileFormats())
    if (name == f.name) return &f;
  return nullptr;
}

Expected<const MeshFileFormat*> meshFormatOf(const std::filesystem::path& path) {
  const std::string ext = toLower(path.extension().string());
  if (ext.size() > 1)
    if (const MeshFileFormat* f = meshFormatNamed(std::string_view(ext).substr(1))) return f;
  return badInput(path.string() + ": unknown mesh format (use " + meshExtensionList() + ", or .osgb/.osgt)");
}

std::string meshExtensionList() {
  std::string list;
  for (const MeshFileFormat& f : meshFileFormats()) list += (list.empty() ? "." : ", .") + std::string(f.name);
  return list;
}

}  // namespace osteon::mesh
