// Binary little-endian PLY: one vertex list with each mesh's colour; ASCII and
// binary files of other writers checked.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "common/Text.h"
#include "detail/MeshFileBytes.h"
#include "mesh/MeshFormats.h"

namespace osteon::mesh::detail {
namespace {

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

enum class PlyEncoding { Ascii, LittleEndian, BigEndian };

struct PlyProperty {
  std::string name;
  int size = 0;  // scalar: bytes; list: the items' bytes
  bool is_float = false;
  int count_size = 0;  // list: the count's bytes; 0 for a scalar
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

std::optional<std::pair<int, bool>> plyType(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return std::pair{1, false};
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return std::pair{2, false};
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32") return std::pair{4, false};
  if (t == "float" || t == "float32") return std::pair{4, true};
  if (t == "double" || t == "float64") return std::pair{8, true};
  return std::nullopt;
}

// One binary value of `size` bytes (a signed integer when signed_int) as a double.
double binaryValue(const unsigned char* p, int size, bool is_float, bool big_endian) {
  uint64_t bits = 0;
  for (int i = 0; i < size; ++i) bits |= static_cast<uint64_t>(p[big_endian ? size - 1 - i : i]) << (8 * i);
  if (is_float) {
    if (size == 4) {
      const uint32_t b = static_cast<uint32_t>(bits);
      float f;
      std::memcpy(&f, &b, sizeof f);
      return f;
    }
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  return static_cast<double>(bits);  // counts and indices: read unsigned; a negative one is too large
}

class PlyBody {
 public:
  PlyBody(std::string_view bytes, size_t start, PlyEncoding encoding)
      : bytes_(bytes), pos_(start), encoding_(encoding), words_(bytes, start) {}

  // The next value of `size` bytes; nullopt at the end of the data or for a word that is not a number.
  std::optional<double> value(int size, bool is_float) {
    if (encoding_ == PlyEncoding::Ascii) return number(words_.nextAnywhere());
    if (bytes_.size() - pos_ < static_cast<size_t>(size)) return std::nullopt;
    const double v = binaryValue(reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_, size, is_float,
                                 encoding_ == PlyEncoding::BigEndian);
    pos_ += static_cast<size_t>(size);
    return v;
  }
  size_t remaining() const { return encoding_ == PlyEncoding::Ascii ? bytes_.size() : bytes_.size() - pos_; }
  bool trailing() {
    if (encoding_ == PlyEncoding::Ascii) return !words_.nextAnywhere().empty();
    return pos_ < bytes_.size();
  }

 private:
  std::string_view bytes_;
  size_t pos_;
  PlyEncoding encoding_;
  Words words_;
};

// The PLY header's encoding and elements with their properties.
struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> elements;
};
Expected<PlyHeader> readPlyHeader(std::string_view header_bytes) {
  Words header(header_bytes);
  std::optional<PlyEncoding> encoding;
  std::vector<PlyElement> elements;
  header.nextLine();  // "ply"
  do {
    const std::string_view key = header.next();
    const std::string at = "PLY header line " + std::to_string(header.line());
    if (key == "format") {
      const std::string_view f = header.next();
      if (f == "ascii")
        encoding = PlyEncoding::Ascii;
      else if (f == "binary_little_endian")
        encoding = PlyEncoding::LittleEndian;
      else if (f == "binary_big_endian")
        encoding = PlyEncoding::BigEndian;
      else
        return badInput(at + ": unknown format '" + std::string(f.substr(0, 30)) + "'");
    } else if (key == "element") {
      PlyElement e;
      e.name = std::string(header.next().substr(0, 64));
      const auto count = integer(header.next());
      if (!count || *count < 0) return badInput(at + ": element '" + e.name + "' has no count");
      e.count = static_cast<uint64_t>(*count);
      elements.push_back(std::move(e));
    } else if (key == "property") {
      if (elements.empty()) return badInput(at + ": a property before any element");
      PlyProperty p;
      std::string_view type = header.next();
      if (type == "list") {
        const auto count_type = plyType(header.next());
        if (!count_type || count_type->second) return badInput(at + ": a list's count must be an integer type");
        p.count_size = count_type->first;
        type = header.next();
      }
      const auto t = plyType(type);
      if (!t) return badInput(at + ": unknown property type '" + std::string(type.substr(0, 30)) + "'");
      p.size = t->first;
      p.is_float = t->second;
      p.name = std::string(header.next().substr(0, 64));
      elements.back().properties.push_back(std::move(p));
    }
  } while (header.nextLine());
  if (!encoding) return badInput("PLY: the header has no 'format' line");
  return PlyHeader{*encoding, std::move(elements)};
}

Expected<MeshFileFacts> checkPly(std::string_view bytes) {
  const size_t header_end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || header_end == std::string_view::npos)
    return badInput("PLY: no 'ply … end_header' header");
  size_t body = bytes.find('\n', header_end);
  body = body == std::string_view::npos ? bytes.size() : body + 1;
  auto header = readPlyHeader(bytes.substr(0, header_end));
  if (!header) return header.error();
  const std::vector<PlyElement>& elements = header->elements;

  MeshFileFacts facts;
  uint64_t vertex_count = 0;
  bool has_faces = false;
  for (const PlyElement& e : elements)
    if (e.name == "vertex") vertex_count = e.count;
  PlyBody data(bytes, body, header->encoding);
  for (const PlyElement& e : elements) {
    // Each instance needs one byte (binary) or one word (ASCII) per property at
    // least: a count beyond that is a truncated file, refused before any loop.
    const uint64_t least = std::max<uint64_t>(1, e.properties.size());
    if (!e.properties.empty() && e.count > data.remaining() / least)
      return badInput("PLY: truncated: the header says " + withThousands(static_cast<long long>(e.count)) + " " +
                      e.name + " elements, the file is too short for them");
    const bool faces = e.name == "face";
    for (uint64_t i = 0; i < e.count && !e.properties.empty(); ++i) {
      const std::string which = "PLY " + e.name + " " + std::to_string(i + 1);
      for (const PlyProperty& p : e.properties) {
        if (p.count_size == 0) {
          const auto v = data.value(p.size, p.is_float);
          if (!v) return badInput(which + ": the data ends or is not a number (truncated?)");
          if (p.is_float && !std::isfinite(*v)) return badInput(which + ": " + p.name + " is not a number");
          continue;
        }
        const auto n = data.value(p.count_size, false);
        if (!n || *n < 0 || *n > 1e6) return badInput(which + ": its list has no count (truncated?)");
        const bool indices = faces && (p.name == "vertex_indices" || p.name == "vertex_index");
        for (long k = 0; k < static_cast<long>(*n); ++k) {
          const auto v = data.value(p.size, p.is_float);
          if (!v) return badInput(which + ": the data ends inside its list (truncated?)");
          if (indices && !(*v >= 0 && *v < static_cast<double>(vertex_count)))
            return badInput(which + ": names vertex " + countText(*v) + ", the file has " +
                            std::to_string(vertex_count));
        }
        if (indices) {
          if (*n < 3)
            return badInput(which + ": a face of " + std::to_string(static_cast<long>(*n)) + " corners (3 at least)");
          facts.triangles += static_cast<uint64_t>(*n) - 2;
          has_faces = true;
        }
      }
    }
  }
  if (data.trailing()) return badInput("PLY: data after the last element the header announces");
  if (!has_faces) return badInput("PLY: holds no faces");
  facts.vertices = vertex_count;
  return facts;
}

Status writePlyFile(const std::vector<TriangleMesh>& meshes, const std::filesystem::path& path) {
  return writeFileAtomically(path, [&](std::ostream& o) { writePly(o, meshes); });
}

}  // namespace

extern const MeshFileFormat kPlyFile{"ply", "binary PLY, one vertex list with each bone's colour", writePlyFile,
                                     checkPly, nullptr};

}  // namespace osteon::mesh::detail
