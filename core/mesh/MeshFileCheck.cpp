#include "mesh/MeshFileCheck.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "common/Text.h"
#include "common/TextFile.h"
#include "common/Vec3.h"
#include "mesh/MeshMetrics.h"

namespace osteon::mesh {
namespace {

// --- whitespace-separated words, for the text formats ----------------------------
class Words {
 public:
  explicit Words(std::string_view text, size_t from = 0) : text_(text), pos_(from) {}
  // The next word of the current line (empty at the line's end); ends the line with nextLine().
  std::string_view next() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  // Any next word, across line ends; empty at the end of the text.
  std::string_view nextAnywhere() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      line_ += text_[pos_] == '\n';
      ++pos_;
    }
    return next();
  }
  bool nextLine() {
    const size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) {
      pos_ = text_.size();
      return false;
    }
    pos_ = end + 1;
    ++line_;
    return true;
  }
  bool atEnd() const { return pos_ >= text_.size(); }
  size_t line() const { return line_; }

 private:
  std::string_view text_;
  size_t pos_;
  size_t line_ = 1;
};

std::optional<double> number(std::string_view word) {
  if (word.empty() || word.size() > 64) return std::nullopt;
  const std::string copy(word);
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> integer(std::string_view word) {
  if (word.empty() || word.size() > 20) return std::nullopt;
  const std::string copy(word);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(copy.c_str(), &end, 10);
  if (end != copy.c_str() + copy.size() || errno == ERANGE) return std::nullopt;
  return v;
}

bool startsWithWord(std::string_view bytes, std::string_view word) {
  size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return bytes.substr(i, word.size()) == word;
}

uint32_t littleEndian32(const unsigned char* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

float littleEndianFloat(const unsigned char* p) {
  const uint32_t bits = littleEndian32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// --- STL -----------------------------------------------------------------------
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

// --- OBJ -----------------------------------------------------------------------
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

// --- PLY -----------------------------------------------------------------------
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

Expected<MeshFileFacts> checkPly(std::string_view bytes) {
  const size_t header_end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || header_end == std::string_view::npos)
    return badInput("PLY: no 'ply … end_header' header");
  size_t body = bytes.find('\n', header_end);
  body = body == std::string_view::npos ? bytes.size() : body + 1;
  Words header(bytes.substr(0, header_end));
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

  MeshFileFacts facts;
  uint64_t vertex_count = 0;
  bool has_faces = false;
  for (const PlyElement& e : elements)
    if (e.name == "vertex") vertex_count = e.count;
  PlyBody data(bytes, body, *encoding);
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

}  // namespace

Expected<MeshFileFacts> checkMeshBytes(std::string_view bytes, MeshFormat format) {
  switch (format) {
    case MeshFormat::Stl:
      return checkStl(bytes);
    case MeshFormat::Obj:
      return checkObj(bytes);
    case MeshFormat::Ply:
      return checkPly(bytes);
  }
  return internalError("unknown mesh format");
}

Expected<MeshFileFacts> checkMeshFile(const std::filesystem::path& file) {
  auto format = meshFormatOf(file);
  if (!format) return format.error();
  auto bytes = readTextFile(file);
  if (!bytes) return bytes.error();
  auto facts = checkMeshBytes(*bytes, *format);
  if (!facts) return badInput(file.string() + ": " + facts.error().message);
  return facts;
}

Status checkReadMesh(const TriangleMesh& mesh, const MeshFileFacts& facts, const std::string& name,
                     std::vector<std::string>& warnings) {
  if (mesh.triangleCount() < facts.triangles)
    return badInput(name + ": the reader gave " + withThousands(static_cast<long long>(mesh.triangleCount())) +
                    " of the " + withThousands(static_cast<long long>(facts.triangles)) + " triangles the file holds");
  size_t degenerate = 0;
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Point3f& a = mesh.positions[mesh.indices[3 * t]];
    const Point3f& b = mesh.positions[mesh.indices[3 * t + 1]];
    const Point3f& c = mesh.positions[mesh.indices[3 * t + 2]];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    degenerate += norm(cross(u, v)) <= 1e-12;
  }
  if (degenerate)
    warnings.push_back(name + ": " + withThousands(static_cast<long long>(degenerate)) +
                       " degenerate (zero-area) triangles");
  const MeshMetrics m = measure(mesh);
  if (!m.watertight())
    warnings.push_back(name + ": the surface is not closed (" + withThousands(m.boundary_edges) + " open edges, " +
                       withThousands(m.non_manifold_edges) + " non-manifold, " + withThousands(m.misoriented_edges) +
                       " misoriented): distances and overlaps assume closed surfaces");
  return {};
}

}  // namespace osteon::mesh
