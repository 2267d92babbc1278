#include "detail/DicomIntegrity.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace osteon::io {
namespace {

constexpr uint32_t kUndefinedLength = 0xffffffff;
constexpr int kMaxNesting = 32;

struct Cursor {
  const std::vector<char>& bytes;
  size_t pos;
  bool big_endian = false;

  bool has(size_t n) const { return pos + n <= bytes.size(); }
  uint16_t u16() {
    const auto* b = reinterpret_cast<const unsigned char*>(&bytes[pos]);
    pos += 2;
    return big_endian ? uint16_t(b[0] << 8 | b[1]) : uint16_t(b[1] << 8 | b[0]);
  }
  uint32_t u32() {
    const auto* b = reinterpret_cast<const unsigned char*>(&bytes[pos]);
    pos += 4;
    return big_endian ? uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | b[3]
                      : uint32_t(b[3]) << 24 | uint32_t(b[2]) << 16 | uint32_t(b[1]) << 8 | b[0];
  }
};

bool hasLongLength(const char vr[2]) {
  static const char* kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
  for (const char* v : kLong)
    if (vr[0] == v[0] && vr[1] == v[1]) return true;
  return false;
}

// Reads an explicit-VR element's VR and length (short or long form) at the cursor.
// Returns false when the file ends inside them.
bool readExplicitVrAndLength(Cursor& c, char vr[2], uint32_t& length) {
  if (!c.has(4)) return false;
  vr[0] = c.bytes[c.pos];
  vr[1] = c.bytes[c.pos + 1];
  c.pos += 2;
  if (!hasLongLength(vr)) {
    length = c.u16();
    return true;
  }
  if (!c.has(6)) return false;
  c.pos += 2;  // reserved
  length = c.u32();
  return true;
}

// Storage SOP classes whose instances are images (PS3.4 B.5): CR, DX, MG, CT,
// enhanced CT, US, US multi-frame, MR, enhanced MR, secondary capture, XA, RF, NM,
// PET, enhanced PET, RT image. A file of these without pixel data is cut short.
bool isImageStorageClass(const std::string& uid) {
  static const char* kImageClasses[] = {
      "1.2.840.10008.5.1.4.1.1.1",    "1.2.840.10008.5.1.4.1.1.1.1",  "1.2.840.10008.5.1.4.1.1.1.2",
      "1.2.840.10008.5.1.4.1.1.2",    "1.2.840.10008.5.1.4.1.1.2.1",  "1.2.840.10008.5.1.4.1.1.6.1",
      "1.2.840.10008.5.1.4.1.1.3.1",  "1.2.840.10008.5.1.4.1.1.4",    "1.2.840.10008.5.1.4.1.1.4.1",
      "1.2.840.10008.5.1.4.1.1.7",    "1.2.840.10008.5.1.4.1.1.12.1", "1.2.840.10008.5.1.4.1.1.12.2",
      "1.2.840.10008.5.1.4.1.1.20",   "1.2.840.10008.5.1.4.1.1.128",  "1.2.840.10008.5.1.4.1.1.130",
      "1.2.840.10008.5.1.4.1.1.481.1"};
  for (const char* c : kImageClasses)
    if (uid == c) return true;
  return false;
}

// A value as text without DICOM's padding (NUL for UIDs, spaces otherwise).
std::string unpadded(const char* data, size_t length) {
  std::string text(data, length);
  while (!text.empty() && (text.back() == '\0' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string tagText(uint16_t group, uint16_t element) {
  char text[16];
  std::snprintf(text, sizeof text, "(%04x,%04x)", group, element);
  return text;
}

class Walker {
 public:
  Walker(const std::vector<char>& bytes, size_t start, bool explicit_vr, bool big_endian)
      : c_{bytes, start, big_endian}, explicit_vr_(explicit_vr) {}

  // Walks elements until `end`, or until an item/sequence delimiter when `end` is
  // undefined. Returns an empty string when well formed, else what broke.
  std::string walk(size_t end, bool until_delimiter, int depth) {
    if (depth > kMaxNesting) return "sequences nested too deep";
    while (until_delimiter ? true : c_.pos < end) {
      if (!c_.has(8)) return "ends inside an element header at byte " + std::to_string(c_.pos);
      const uint16_t group = c_.u16(), element = c_.u16();
      if (group == 0xfffe) {  // items and delimiters always have a 4-byte length
        const uint32_t length = c_.u32();
        if (element == 0xe00d || element == 0xe0dd) return until_delimiter ? "" : "unexpected delimiter";
        if (element != 0xe000) return "malformed item tag " + tagText(group, element);
        if (std::string e = value(length, true, depth); !e.empty()) return e;
        continue;
      }
      uint32_t length = 0;
      bool sequence = false;
      if (explicit_vr_) {
        char vr[2];
        if (!readExplicitVrAndLength(c_, vr, length)) return "ends inside the header of " + tagText(group, element);
        if (vr[0] < 'A' || vr[0] > 'Z' || vr[1] < 'A' || vr[1] > 'Z')
          return "invalid value representation at " + tagText(group, element);
        sequence = vr[0] == 'S' && vr[1] == 'Q';
      } else {
        length = c_.u32();
        sequence = length == kUndefinedLength;
      }
      if (depth == 0 && group == 0x7fe0 && element == 0x0010) has_pixel_data_ = true;
      if (depth == 0 && group == 0x0028 && element == 0x0010) has_rows_ = true;
      if (std::string e = value(length, sequence || length == kUndefinedLength, depth); !e.empty())
        return tagText(group, element) + ": " + e;
    }
    return c_.pos == end ? "" : "an element runs past its container";
  }

  bool hasPixelData() const { return has_pixel_data_; }
  bool hasRows() const { return has_rows_; }

 private:
  std::string value(uint32_t length, bool nested, int depth) {
    if (length == kUndefinedLength) {
      if (!nested) return "undefined length outside a sequence";
      return walk(0, true, depth + 1);
    }
    if (!c_.has(length))
      return "claims " + std::to_string(length) + " bytes but the file ends " +
             std::to_string(c_.bytes.size() - c_.pos) + " bytes later (truncated)";
    c_.pos += length;
    return "";
  }

  Cursor c_;
  bool explicit_vr_;
  bool has_pixel_data_ = false;
  bool has_rows_ = false;  // (0028,0010): the data set describes an image
};

}  // namespace

Expected<DicomProbe> probeDicomFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return badInput(name + ": cannot open for reading");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 132 || std::string(&bytes[128], 4) != "DICM") return DicomProbe::NotDicom;

  // File meta information: group 0002, always explicit VR little endian.
  Cursor scan{bytes, 132};
  std::string transfer_syntax, sop_class;
  const std::string truncated_meta = name + ": truncated DICOM file (ends in the file meta information)";
  while (scan.has(8)) {
    const size_t element_start = scan.pos;
    const uint16_t group = scan.u16(), element = scan.u16();
    if (group != 0x0002) {
      scan.pos = element_start;
      break;
    }
    char vr[2];
    uint32_t length = 0;
    if (!readExplicitVrAndLength(scan, vr, length) || !scan.has(length)) return badInput(truncated_meta);
    if (element == 0x0010) transfer_syntax = unpadded(&bytes[scan.pos], length);
    if (element == 0x0002) sop_class = unpadded(&bytes[scan.pos], length);
    scan.pos += length;
  }
  if (!scan.has(8)) return badInput(name + ": truncated DICOM file (no data set after the file meta information)");
  const size_t dataset_start = scan.pos;
  if (transfer_syntax == "1.2.840.10008.1.2.1.99") return DicomProbe::WellFormed;  // deflated: GDCM inflates it
  const bool implicit_vr = transfer_syntax == "1.2.840.10008.1.2";
  const bool big_endian = transfer_syntax == "1.2.840.10008.1.2.2";
  Walker dataset(bytes, dataset_start, !implicit_vr, big_endian);
  if (std::string why = dataset.walk(bytes.size(), false, 0); !why.empty())
    return badInput(name + ": truncated or corrupt DICOM file: " + why);
  if (dataset.hasPixelData()) return DicomProbe::WellFormed;
  // Cut exactly between two elements before its pixels, an image file still parses.
  if (isImageStorageClass(sop_class) || dataset.hasRows())
    return badInput(name + ": truncated DICOM file: an image (" + (sop_class.empty() ? "with Rows" : sop_class) +
                    ") without pixel data");
  return DicomProbe::NoImage;
}

}  // namespace osteon::io
