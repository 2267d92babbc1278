// Binary STL: all meshes as one solid (STL has no names or colours); binary and
// ASCII files checked.
#include <cmath>
#include <string>

#include "common/Text.h"
#include "detail/MeshFileBytes.h"
#include "mesh/MeshFormats.h"

namespace osteon::mesh::detail {
namespace {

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
      const Point3f &a = m.positions[m.indices[t]], &b = m.positions[m.indices[t + 1]],
                    &c = m.positions[m.indices[t + 2]];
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

Status writeStlFile(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path) {
  return writeFileAtomically(path, [&](std::ostream& o) { writeStl(o, meshes); });
}

constexpr size_t kStlHeader = 84, kStlTriangle = 50;

Expected<MeshFileFacts> checkAsciiStl(std::string_view text) {
  Words words(text);
  MeshFileFacts facts;
  bool in_solid = false;
  for (std::string_view w = words.nextAnywhere(); !w.empty(); w = words.nextAnywhere()) {
    const std::string at = " (line " + std::to_string(words.line()) + ")";
    if (w == "solid") {
      if (in_solid) return badInput("ASCII STL: 'solid' inside a solid" + at);
      in_solid = true;
      words.nextLine();  // the solid's name
      continue;
    }
    if (w == "endsolid") {
      if (!in_solid) return badInput("ASCII STL: 'endsolid' without its 'solid'" + at);
      in_solid = false;
      words.nextLine();
      continue;
    }
    if (w != "facet" || !in_solid)
      return badInput("ASCII STL: '" + std::string(w.substr(0, 20)) + "' where a facet should start" + at);
    const std::string facet = "ASCII STL: facet " + std::to_string(facts.triangles + 1) + at;
    if (words.nextAnywhere() != "normal") return badInput(facet + ": no 'normal'");
    for (int i = 0; i < 3; ++i)
      if (!number(words.nextAnywhere())) return badInput(facet + ": its normal is not three numbers");
    if (words.nextAnywhere() != "outer" || words.nextAnywhere() != "loop") return badInput(facet + ": no 'outer loop'");
    for (int v = 0; v < 3; ++v) {
      if (words.nextAnywhere() != "vertex") return badInput(facet + ": fewer than three vertices (truncated?)");
      for (int i = 0; i < 3; ++i)
        if (!number(words.nextAnywhere()))
          return badInput(facet + ": vertex " + std::to_string(v + 1) + " is not three numbers");
    }
    if (words.nextAnywhere() != "endloop" || words.nextAnywhere() != "endfacet")
      return badInput(facet + ": not closed by 'endloop' and 'endfacet' (truncated, or more than three vertices)");
    ++facts.triangles;
  }
  if (in_solid)
    return badInput("ASCII STL: ends before 'endsolid' (truncated?) after " + std::to_string(facts.triangles) +
                    " triangles");
  if (facts.triangles == 0) return badInput("ASCII STL: holds no triangles");
  facts.vertices = 3 * facts.triangles;
  return facts;
}

Expected<MeshFileFacts> checkStl(std::string_view bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() >= kStlHeader) {
    const uint64_t count = littleEndian32(data + 80);
    const uint64_t expected = kStlHeader + kStlTriangle * count;
    if (bytes.size() == expected) {
      if (count == 0) return badInput("binary STL: holds no triangles");
      for (uint64_t t = 0; t < count; ++t)
        for (size_t c = 0; c < 12; ++c)  // the normal and three vertices
          if (!std::isfinite(littleEndianFloat(data + kStlHeader + kStlTriangle * t + 4 * c)))
            return badInput("binary STL: triangle " + std::to_string(t + 1) + " has a coordinate that is not a number");
      return MeshFileFacts{count, 3 * count};
    }
    // "solid" opens ASCII files, and some binary headers too: a binary file is
    // recognised by its size, so an ASCII one is whatever starts with "solid" and is not.
    if (!startsWithWord(bytes, "solid"))
      return badInput("truncated binary STL: its header says " + withThousands(static_cast<long long>(count)) +
                      " triangles (" + withThousands(static_cast<long long>(expected)) + " bytes), the file has " +
                      withThousands(static_cast<long long>(bytes.size())) + " bytes");
  } else if (!startsWithWord(bytes, "solid")) {
    return badInput("too short for an STL file (" + std::to_string(bytes.size()) +
                    " bytes; a binary STL has 84 at least)");
  }
  return checkAsciiStl(bytes);
}

}  // namespace

extern const MeshFileFormat kStlFile{"stl", "binary STL, all bones as one solid (no names or colours)", writeStlFile,
                                     checkStl, nullptr};

}  // namespace osteon::mesh::detail
