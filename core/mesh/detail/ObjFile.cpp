// Wavefront OBJ: one named object and material each, the colours in a .mtl beside it.
#include <sstream>
#include <string>

#include "detail/MeshFileBytes.h"
#include "mesh/MeshFormats.h"

namespace osteon::mesh::detail {
namespace {

void writeObj(std::ostream& out, const std::vector<TriangleMesh>& meshes, const std::string& mtl_name) {
  out << "# osteon bone meshes, LPS millimetres\nmtllib " << mtl_name << "\n";
  size_t base = 1;
  for (const TriangleMesh& m : meshes) {
    out << "o " << m.name << "\nusemtl " << m.name << "\n";
    for (const Point3f& p : m.positions) out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
      out << "f " << base + m.indices[t] << ' ' << base + m.indices[t + 1] << ' ' << base + m.indices[t + 2] << '\n';
    base += m.positions.size();
  }
}

std::string mtlText(const std::vector<TriangleMesh>& meshes) {
  std::ostringstream out;
  for (const TriangleMesh& m : meshes)
    out << "newmtl " << m.name << "\nKd " << m.color[0] << ' ' << m.color[1] << ' ' << m.color[2] << "\n\n";
  return out.str();
}

Status writeObjFile(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path) {
  std::filesystem::path mtl = path;
  mtl.replace_extension(".mtl");
  if (Status s = writeFileAtomically(mtl, [&](std::ostream& o) { o << mtlText(meshes); }); !s) return s;
  return writeFileAtomically(path, [&](std::ostream& o) { writeObj(o, meshes, mtl.filename().string()); });
}

Expected<MeshFileFacts> checkObj(std::string_view text) {
  MeshFileFacts facts;
  long long largest_reference = 0;
  size_t largest_reference_line = 0;
  Words words(text);
  do {
    const std::string_view key = words.next();
    const std::string at = "OBJ line " + std::to_string(words.line());
    if (key == "v") {
      for (int i = 0; i < 3; ++i)
        if (!number(words.next())) return badInput(at + ": a vertex is not three numbers");
      ++facts.vertices;
    } else if (key == "f") {
      long long corners = 0;
      for (std::string_view w = words.next(); !w.empty(); w = words.next()) {
        const auto index = integer(w.substr(0, w.find('/')));  // "7", "7/2", "7//3", "7/2/3"
        const long long v = index ? *index : 0;
        if (v == 0) return badInput(at + ": '" + std::string(w.substr(0, 20)) + "' is not a vertex number");
        if (v < 0 && v < -static_cast<long long>(facts.vertices))  // not -v: it overflows for the least long long
          return badInput(at + ": vertex " + std::to_string(v) + " reaches before the first vertex");
        if (v > largest_reference) {
          largest_reference = v;
          largest_reference_line = words.line();
        }
        ++corners;
      }
      if (corners < 3) return badInput(at + ": a face of " + std::to_string(corners) + " corners (3 at least)");
      facts.triangles += static_cast<uint64_t>(corners - 2);
    }
  } while (words.nextLine());
  if (largest_reference > static_cast<long long>(facts.vertices))
    return badInput("OBJ line " + std::to_string(largest_reference_line) + ": a face names vertex " +
                    std::to_string(largest_reference) + ", the file has " + std::to_string(facts.vertices));
  if (facts.triangles == 0) return badInput("OBJ: holds no faces");
  return facts;
}

}  // namespace

extern const MeshFileFormat kObjFile{"obj", "Wavefront OBJ, a named object each, colours in a .mtl beside it",
                                     writeObjFile, checkObj, nullptr};

}  // namespace osteon::mesh::detail
