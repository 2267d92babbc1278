// glTF 2.0 binary (.glb), for web viewers and game engines: one node, mesh and
// material per bone, positions, smooth normals and 32-bit indices in the binary
// chunk. The bones stay in LPS millimetres under a root node whose matrix turns
// them into glTF's frame (metres, +Y up, +Z forward: X = L, Y = S, Z = −P), so a
// viewer shows the patient upright and the file reads back to the same floats.
// The reader takes what other writers make too: any node tree (matrix or TRS),
// 8-, 16- or 32-bit indices, interleaved views; triangles only.
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "detail/MeshFileBytes.h"
#include "mesh/MeshFormats.h"

namespace osteon::mesh::detail {
namespace {

using nlohmann::json;
using Matrix = std::array<double, 16>;  // column-major, as glTF stores it

constexpr uint32_t kMagic = 0x46546C67, kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;
constexpr int kFloat = 5126, kUnsignedByte = 5121, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kTriangles = 4;
// Limits a file's nodes could otherwise push past the stack or memory: one mesh
// placed by many nodes is read once per node.
constexpr int kDeepestNode = 256;
constexpr uint64_t kMostVertices = 50'000'000;

// LPS millimetres → glTF metres, and back.
constexpr Matrix kLpsToGltf = {0.001, 0, 0, 0, 0, 0, -0.001, 0, 0, 0.001, 0, 0, 0, 0, 0, 1};
constexpr Matrix kGltfToLps = {1000, 0, 0, 0, 0, 0, 1000, 0, 0, -1000, 0, 0, 0, 0, 0, 1};
constexpr Matrix kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}

// --- writing ---------------------------------------------------------------------

std::vector<Point3f> vertexNormals(const TriangleMesh& m) {
  std::vector<std::array<double, 3>> sum(m.positions.size(), {0, 0, 0});
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Point3f &a = m.positions[m.indices[t]], &b = m.positions[m.indices[t + 1]],
                  &c = m.positions[m.indices[t + 2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    for (int e = 0; e < 3; ++e)
      for (int i = 0; i < 3; ++i) sum[m.indices[t + e]][i] += n[i];  // area-weighted
  }
  std::vector<Point3f> normals(sum.size(), Point3f{0, 0, 1});
  for (size_t i = 0; i < sum.size(); ++i) {
    const double len = std::sqrt(sum[i][0] * sum[i][0] + sum[i][1] * sum[i][1] + sum[i][2] * sum[i][2]);
    if (len > 0)
      normals[i] = {static_cast<float>(sum[i][0] / len), static_cast<float>(sum[i][1] / len),
                    static_cast<float>(sum[i][2] / len)};
  }
  return normals;
}

class BinaryChunk {
 public:
  // Appends `bytes` as a buffer view (4-byte aligned) for `target`; its index.
  size_t addView(const void* data, size_t bytes, int target, json& views) {
    const size_t offset = data_.size();
    data_.resize(offset + ((bytes + 3) & ~size_t{3}), 0);
    std::memcpy(data_.data() + offset, data, bytes);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    return views.size() - 1;
  }
  const std::vector<char>& bytes() const { return data_; }

 private:
  std::vector<char> data_;
};

json vec3Accessor(size_t view, const std::vector<Point3f>& points, bool with_bounds) {
  json a = {{"bufferView", view}, {"componentType", kFloat}, {"count", points.size()}, {"type", "VEC3"}};
  if (with_bounds) {  // POSITION must say its bounds
    Point3f lo = points.empty() ? Point3f{0, 0, 0} : points[0], hi = lo;
    for (const Point3f& p : points)
      for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
    a["min"] = lo;
    a["max"] = hi;
  }
  return a;
}

void writeGlb(std::ostream& out, const std::vector<TriangleMesh>& meshes) {
  constexpr int kVertices = 34962, kIndices = 34963;
  json doc = {{"asset", {{"version", "2.0"}, {"generator", "osteon"}}}, {"scene", 0}};
  json nodes = json::array(), gltf_meshes = json::array(), materials = json::array(), accessors = json::array(),
       views = json::array();
  nodes.push_back({{"name", "LPS millimetres to glTF metres"}, {"matrix", kLpsToGltf}, {"children", json::array()}});
  BinaryChunk bin;
  for (const TriangleMesh& m : meshes) {
    const size_t i = gltf_meshes.size();
    const std::vector<Point3f> normals = vertexNormals(m);
    accessors.push_back(
        vec3Accessor(bin.addView(m.positions.data(), 12 * m.positions.size(), kVertices, views), m.positions, true));
    accessors.push_back(
        vec3Accessor(bin.addView(normals.data(), 12 * normals.size(), kVertices, views), normals, false));
    accessors.push_back({{"bufferView", bin.addView(m.indices.data(), 4 * m.indices.size(), kIndices, views)},
                         {"componentType", kUnsignedInt},
                         {"count", m.indices.size()},
                         {"type", "SCALAR"}});
    materials.push_back({{"name", m.name},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {m.color[0], m.color[1], m.color[2], 1.0}},
                           {"metallicFactor", 0.0},
                           {"roughnessFactor", 0.7}}}});
    json primitive = {{"attributes", {{"POSITION", 3 * i}, {"NORMAL", 3 * i + 1}}},
                      {"indices", 3 * i + 2},
                      {"material", i},
                      {"mode", kTriangles}};
    gltf_meshes.push_back({{"name", m.name}, {"primitives", json::array({primitive})}});
    nodes[0]["children"].push_back(nodes.size());
    nodes.push_back({{"name", m.name}, {"mesh", i}});
  }
  doc["scenes"] = {{{"nodes", {0}}}};
  doc["nodes"] = nodes;
  doc["meshes"] = gltf_meshes;
  doc["materials"] = materials;
  doc["accessors"] = accessors;
  doc["bufferViews"] = views;
  doc["buffers"] = {{{"byteLength", bin.bytes().size()}}};
  std::string text = doc.dump();
  text.resize((text.size() + 3) & ~size_t{3}, ' ');
  putBinary(out, kMagic);
  putBinary(out, uint32_t{2});
  putBinary(out, static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.bytes().size()));
  putBinary(out, static_cast<uint32_t>(text.size()));
  putBinary(out, kJsonChunk);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  putBinary(out, static_cast<uint32_t>(bin.bytes().size()));
  putBinary(out, kBinChunk);
  out.write(bin.bytes().data(), static_cast<std::streamsize>(bin.bytes().size()));
}

Status writeGlbFile(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path) {
  return writeFileAtomically(path, [&](std::ostream& o) { writeGlb(o, meshes); });
}

// --- reading ---------------------------------------------------------------------

Error glbError(const std::string& why) { return badInput("glTF: " + why); }

// doc[key][index] when it is an object; nullptr otherwise.
const json* elementOf(const json& doc, const char* key, const json& index) {
  if (!index.is_number_unsigned()) return nullptr;
  const auto it = doc.find(key);
  if (it == doc.end() || !it->is_array() || index.get<uint64_t>() >= it->size()) return nullptr;
  const json& e = (*it)[index.get<size_t>()];
  return e.is_object() ? &e : nullptr;
}

uint64_t unsignedOf(const json& object, const char* key, uint64_t fallback) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number_unsigned() ? it->get<uint64_t>() : fallback;
}

MeshFileFacts factsOf(const std::vector<TriangleMesh>& meshes) {
  MeshFileFacts facts;
  for (const TriangleMesh& m : meshes) facts.triangles += m.triangleCount(), facts.vertices += m.positions.size();
  return facts;
}

// A material's base colour (its alpha left out); none when it has none.
std::optional<Rgb> colourOf(const json* material) {
  if (!material) return std::nullopt;
  const auto pbr = material->find("pbrMetallicRoughness");
  if (pbr == material->end() || !pbr->is_object()) return std::nullopt;
  const json colour = pbr->value("baseColorFactor", json());
  if (!colour.is_array() || colour.size() < 3) return std::nullopt;
  for (size_t c = 0; c < 3; ++c)
    if (!colour[c].is_number()) return std::nullopt;
  return Rgb{colour[0].get<double>(), colour[1].get<double>(), colour[2].get<double>()};
}

class GlbReader {
 public:
  GlbReader(const json& doc, std::string_view bin) : doc_(doc), bin_(bin) {}

  // The accessor's values (components per element: 3 for VEC3, 1 for SCALAR), all
  // within the binary chunk, as doubles.
  Expected<std::vector<double>> values(const json& index, const char* type, int components, bool want_float) const {
    const json* a = elementOf(doc_, "accessors", index);
    if (!a) return glbError("an accessor that is not there");
    if (a->value("type", "") != type) return glbError(std::string("an accessor that should be ") + type);
    const uint64_t component = unsignedOf(*a, "componentType", 0), count = unsignedOf(*a, "count", 0);
    const int size = component == kFloat || component == kUnsignedInt ? 4 : component == kUnsignedShort ? 2 : 1;
    if (want_float ? component != kFloat
                   : component != kUnsignedByte && component != kUnsignedShort && component != kUnsignedInt)
      return glbError("accessor " + index.dump() + " has component type " + std::to_string(component));
    const json* view = elementOf(doc_, "bufferViews", a->value("bufferView", json()));
    if (!view) return glbError("accessor " + index.dump() + " has no buffer view (sparse accessors are not read)");
    if (unsignedOf(*view, "buffer", 1) != 0) return glbError("a buffer view outside the file's binary chunk");
    const uint64_t view_offset = unsignedOf(*view, "byteOffset", 0), view_length = unsignedOf(*view, "byteLength", 0);
    const uint64_t element_size = static_cast<uint64_t>(size) * components;
    const uint64_t stride = unsignedOf(*view, "byteStride", element_size), offset = unsignedOf(*a, "byteOffset", 0);
    if (view_offset > bin_.size() || view_length > bin_.size() - view_offset)
      return glbError("buffer view reaches past the binary chunk (" + std::to_string(bin_.size()) + " bytes)");
    const uint64_t room = offset <= view_length ? view_length - offset : 0;  // bytes the elements may span
    if (stride < element_size || count == 0 || element_size > room || count - 1 > (room - element_size) / stride)
      return glbError("accessor " + index.dump() + " holds " + std::to_string(count) +
                      " elements, its buffer view is too short for them");
    std::vector<double> out;
    out.reserve(count * components);  // bounded by the chunk's size, checked above
    const auto* base = reinterpret_cast<const unsigned char*>(bin_.data()) + view_offset + offset;
    for (uint64_t e = 0; e < count; ++e)
      for (int c = 0; c < components; ++c) {
        const unsigned char* p = base + e * stride + static_cast<uint64_t>(c) * size;
        if (want_float)
          out.push_back(littleEndianFloat(p));
        else
          out.push_back(size == 4 ? littleEndian32(p) : size == 2 ? p[0] | p[1] << 8 : p[0]);
      }
    return out;
  }

  // The mesh's triangles, placed by `place`, with its first primitive's colour.
  Expected<TriangleMesh> mesh(const json& index, const Matrix& place) const {
    const json* m = elementOf(doc_, "meshes", index);
    if (!m || !m->contains("primitives") || !(*m)["primitives"].is_array()) return glbError("a mesh that is not there");
    TriangleMesh out;
    out.name = m->value("name", "");
    out.color = {0.8, 0.8, 0.8};
    for (const json& p : (*m)["primitives"]) {
      if (!p.is_object() || !p.contains("attributes") || !p["attributes"].is_object())
        return glbError("a primitive without attributes");
      if (unsignedOf(p, "mode", kTriangles) != kTriangles)
        return glbError("a primitive of lines, points or strips (only triangles are read)");
      auto positions = values(p["attributes"].value("POSITION", json()), "VEC3", 3, true);
      if (!positions) return positions.error();
      const size_t vertices = positions->size() / 3, base = out.positions.size();
      std::vector<double> indices;
      if (p.contains("indices")) {
        auto read = values(p["indices"], "SCALAR", 1, false);
        if (!read) return read.error();
        indices = std::move(*read);
      } else {
        for (size_t v = 0; v < vertices; ++v) indices.push_back(static_cast<double>(v));
      }
      if (indices.size() % 3)
        return glbError("a primitive of " + std::to_string(indices.size()) + " indices, not triangles");
      for (double i : indices)
        if (i >= static_cast<double>(vertices))
          return glbError("an index names vertex " + std::to_string(static_cast<uint64_t>(i)) + ", the primitive has " +
                          std::to_string(vertices));
      for (size_t v = 0; v < vertices; ++v) {
        const double* x = positions->data() + 3 * v;
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
          return glbError("a position that is not a number");
        Point3f q;
        for (int r = 0; r < 3; ++r)
          q[r] = static_cast<float>(place[r] * x[0] + place[4 + r] * x[1] + place[8 + r] * x[2] + place[12 + r]);
        out.positions.push_back(q);
      }
      for (double i : indices) out.indices.push_back(static_cast<uint32_t>(base + static_cast<size_t>(i)));
      if (base == 0)
        if (const auto colour = colourOf(elementOf(doc_, "materials", p.value("material", json()))))
          out.color = *colour;
    }
    return out;
  }

  // Every mesh under node `index`, its transform composed with `parent`'s.
  Status node(const json& index, const Matrix& parent, std::vector<bool>& seen, std::vector<TriangleMesh>& out,
              int depth = 0) const {
    const json* n = elementOf(doc_, "nodes", index);
    if (!n) return glbError("a node that is not there");
    if (depth > kDeepestNode) return glbError("nodes nested deeper than " + std::to_string(kDeepestNode));
    if (seen[index.get<size_t>()]) return glbError("node " + index.dump() + " is its own ancestor, or in two places");
    seen[index.get<size_t>()] = true;
    auto local = localMatrix(*n);
    if (!local) return local.error();
    const Matrix placed = multiply(parent, *local);
    if (n->contains("mesh")) {
      if (factsOf(out).vertices > kMostVertices)
        return glbError("more than " + std::to_string(kMostVertices) + " vertices");
      auto m = mesh((*n)["mesh"], multiply(kGltfToLps, placed));
      if (!m) return m.error();
      if (n->contains("name") && (*n)["name"].is_string()) m->name = (*n)["name"].get<std::string>();
      out.push_back(std::move(*m));
    }
    if (auto children = n->find("children"); children != n->end() && children->is_array())
      for (const json& child : *children)
        if (Status s = node(child, placed, seen, out, depth + 1); !s) return s;
    return {};
  }

 private:
  static Expected<Matrix> localMatrix(const json& n) {
    Matrix m = kIdentity;
    if (const auto it = n.find("matrix"); it != n.end()) {
      if (!it->is_array() || it->size() != 16) return glbError("a node matrix that is not 16 numbers");
      for (size_t i = 0; i < 16; ++i) {
        if (!(*it)[i].is_number()) return glbError("a node matrix that is not 16 numbers");
        m[i] = (*it)[i].get<double>();
      }
      return m;
    }
    std::array<double, 3> t{0, 0, 0}, s{1, 1, 1};
    std::array<double, 4> q{0, 0, 0, 1};
    const auto numbers = [&](const char* key, double* into, size_t count) {
      const auto it = n.find(key);
      if (it == n.end()) return true;
      if (!it->is_array() || it->size() != count) return false;
      for (size_t i = 0; i < count; ++i) {
        if (!(*it)[i].is_number()) return false;
        into[i] = (*it)[i].get<double>();
      }
      return true;
    };
    if (!numbers("translation", t.data(), 3) || !numbers("rotation", q.data(), 4) || !numbers("scale", s.data(), 3))
      return glbError("a node's translation, rotation or scale is not numbers");
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    const double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),
                         2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                         2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y)};
    for (int c = 0; c < 3; ++c)
      for (int row = 0; row < 3; ++row) m[c * 4 + row] = r[c * 3 + row] * s[c];
    for (int row = 0; row < 3; ++row) m[12 + row] = t[row];
    return m;
  }

  const json& doc_;
  std::string_view bin_;
};

Expected<std::vector<TriangleMesh>> readGlb(std::string_view bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 20 || littleEndian32(data) != kMagic) return glbError("not a binary glTF file (no 'glTF' header)");
  if (littleEndian32(data + 4) != 2)
    return glbError("version " + std::to_string(littleEndian32(data + 4)) + " (2 is read)");
  if (littleEndian32(data + 8) != bytes.size())
    return glbError("truncated: its header says " + std::to_string(littleEndian32(data + 8)) + " bytes, the file has " +
                    std::to_string(bytes.size()));
  const uint64_t json_length = littleEndian32(data + 12);
  if (littleEndian32(data + 16) != kJsonChunk || json_length > bytes.size() - 20)
    return glbError("the first chunk is not a whole JSON chunk");
  std::string_view bin;
  const uint64_t bin_at = 20 + json_length;
  if (bytes.size() - bin_at >= 8) {
    const uint64_t bin_length = littleEndian32(data + bin_at);
    if (littleEndian32(data + bin_at + 4) != kBinChunk || bin_length > bytes.size() - bin_at - 8)
      return glbError("the second chunk is not a whole binary chunk");
    bin = bytes.substr(bin_at + 8, bin_length);
  }
  const json doc = json::parse(bytes.substr(20, json_length), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return glbError("its JSON chunk is not valid JSON");
  const GlbReader reader(doc, bin);
  std::vector<TriangleMesh> meshes;
  const size_t node_count = doc.contains("nodes") && doc["nodes"].is_array() ? doc["nodes"].size() : 0;
  std::vector<bool> seen(node_count, false);
  const json* scene = elementOf(doc, "scenes", doc.value("scene", json(0)));
  if (scene && scene->contains("nodes") && (*scene)["nodes"].is_array()) {
    for (const json& root : (*scene)["nodes"])
      if (Status s = reader.node(root, kIdentity, seen, meshes); !s) return s.error();
  } else if (doc.contains("meshes") && doc["meshes"].is_array()) {  // no scene: every mesh as it is
    for (size_t i = 0; i < doc["meshes"].size(); ++i) {
      auto m = reader.mesh(json(i), kGltfToLps);
      if (!m) return m.error();
      meshes.push_back(std::move(*m));
    }
  }
  if (factsOf(meshes).triangles == 0) return glbError("holds no triangles");
  return meshes;
}

Expected<MeshFileFacts> checkGlb(std::string_view bytes) {
  auto meshes = readGlb(bytes);
  if (!meshes) return meshes.error();
  return factsOf(*meshes);
}

}  // namespace

extern const MeshFileFormat kGlbFile{"glb", "glTF 2.0 binary, for web viewers and game engines: a named node each",
                                     writeGlbFile, checkGlb, readGlb};

}  // namespace osteon::mesh::detail
