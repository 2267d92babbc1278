#include "mesh/MeshExport.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cerrno>
#include <fstream>
#include <functional>
#include <sstream>

#include "common/AtomicFile.h"

namespace osteon::mesh {
namespace {

Status failed(const std::filesystem::path& path) {
  return internalError(path.string() + ": could not write (" + std::strerror(errno) + ")");
}

template <class T>
void putBinary(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

void writeStl(std::ostream& out, const std::vector<TriangleMesh>& meshes) {
  std::string header = "osteon:";
  for (const TriangleMesh& m : meshes) header += " " + m.name;
  header.resize(80, ' ');
  out.write(header.data(), 80);
  uint32_t triangles = 0;
  for (const TriangleMesh& m : meshes) triangles += static_cast<uint32_t>(m.triangleCount());
  putBinary(out, triangles);
  for (const TriangleMesh& m : meshes)
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const Point3f &a = m.positions[m.indices[t]], &b = m.positions[m.indices[t + 1]], &c = m.positions[m.indices[t + 2]];
      float n[3] = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                    (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (float& x : n) x = len > 0 ? x / len : 0;
      out.write(reinterpret_cast<const char*>(n), sizeof n);
      for (const Point3f* p : {&a, &b, &c}) out.write(reinterpret_cast<const char*>(p->data()), 12);
      putBinary(out, uint16_t{0});
    }
}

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

void writePly(std::ostream& out, const std::vector<TriangleMesh>& meshes) {
  size_t vertices = 0, faces = 0;
  for (const TriangleMesh& m : meshes) vertices += m.positions.size(), faces += m.triangleCount();
  out << "ply\nformat binary_little_endian 1.0\ncomment osteon bone meshes, LPS millimetres\n";
  for (const TriangleMesh& m : meshes) out << "comment bone " << m.name << "\n";
  out << "element vertex " << vertices << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face " << faces
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const TriangleMesh& m : meshes) {
    uint8_t rgb[3];
    for (int c = 0; c < 3; ++c) rgb[c] = static_cast<uint8_t>(std::lround(std::clamp(m.color[c], 0.0, 1.0) * 255));
    for (const Point3f& p : m.positions) {
      out.write(reinterpret_cast<const char*>(p.data()), 12);
      out.write(reinterpret_cast<const char*>(rgb), 3);
    }
  }
  int32_t base = 0;
  for (const TriangleMesh& m : meshes) {
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      putBinary(out, uint8_t{3});
      for (int e = 0; e < 3; ++e) putBinary(out, static_cast<int32_t>(base + static_cast<int32_t>(m.indices[t + e])));
    }
    base += static_cast<int32_t>(m.positions.size());
  }
}

Status writeWith(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  if (Status s = prepareOutputFolder(path); !s) return s;
  AtomicOutput output(path);
  {
    std::ofstream out(output.tempPath(), std::ios::binary);
    if (!out) return failed(path);
    write(out);
    out.flush();
    if (!out) return failed(path);
  }
  return output.commit();
}

}  // namespace

Expected<MeshFormat> meshFormatOf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".stl") return MeshFormat::Stl;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  return badInput(path.string() + ": unknown mesh format (use .stl, .obj, .ply, or .osgb/.osgt)");
}

Status writeMeshes(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path) {
  auto format = meshFormatOf(path);
  if (!format) return format.error();
  switch (*format) {
    case MeshFormat::Stl: return writeWith(path, [&](std::ostream& o) { writeStl(o, meshes); });
    case MeshFormat::Ply: return writeWith(path, [&](std::ostream& o) { writePly(o, meshes); });
    case MeshFormat::Obj: {
      std::filesystem::path mtl = path;
      mtl.replace_extension(".mtl");
      if (Status s = writeWith(mtl, [&](std::ostream& o) { o << mtlText(meshes); }); !s) return s;
      return writeWith(path, [&](std::ostream& o) { writeObj(o, meshes, mtl.filename().string()); });
    }
  }
  return internalError("unreachable mesh format");
}

}  // namespace osteon::mesh
