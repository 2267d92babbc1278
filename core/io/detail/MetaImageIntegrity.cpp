#include "detail/PayloadChecks.h"

#include <cstdint>
#include <fstream>
#include <map>
#include <system_error>
#include <vector>

#include <zlib.h>

#include "common/Text.h"

namespace osteon::io {
namespace {

int elementBytes(const std::string& type) {
  static const std::map<std::string, int> kSizes = {{"MET_CHAR", 1},       {"MET_UCHAR", 1}, {"MET_SHORT", 2},
                                                    {"MET_USHORT", 2},     {"MET_INT", 4},   {"MET_UINT", 4},
                                                    {"MET_LONG", 4},       {"MET_ULONG", 4}, {"MET_LONG_LONG", 8},
                                                    {"MET_ULONG_LONG", 8}, {"MET_FLOAT", 4}, {"MET_DOUBLE", 8}};
  const auto it = kSizes.find(type);
  return it == kSizes.end() ? 0 : it->second;
}

// Inflates the zlib stream that `in` holds from its current position, chunk by
// chunk, and returns the number of bytes it decodes to, or -1 when the stream is
// cut short or corrupt.
int64_t inflatedSize(std::istream& in) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return -1;
  std::vector<unsigned char> input(1 << 16), output(1 << 20);
  int64_t total = 0;
  int code = Z_OK;
  while (code == Z_OK) {
    if (z.avail_in == 0) {
      in.read(reinterpret_cast<char*>(input.data()), static_cast<std::streamsize>(input.size()));
      z.next_in = input.data();
      z.avail_in = static_cast<uInt>(in.gcount());
      if (z.avail_in == 0) break;  // the file ended before the stream did
    }
    z.next_out = output.data();
    z.avail_out = static_cast<uInt>(output.size());
    code = inflate(&z, Z_NO_FLUSH);
    total += static_cast<int64_t>(output.size() - z.avail_out);
  }
  inflateEnd(&z);
  return code == Z_STREAM_END ? total : -1;
}

}  // namespace

Status checkMetaImageFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return badInput(name + ": cannot open for reading");
  std::map<std::string, std::string> fields;
  std::string line;
  while (std::getline(in, line)) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = trim(line.substr(0, eq));
    fields[key] = trim(line.substr(eq + 1));
    if (key == "ElementDataFile") break;  // the data follow this line
  }
  if (!fields.count("ElementDataFile") || !fields.count("DimSize")) return {};  // ITK will name what is missing
  auto dims = parseNumbers(fields["DimSize"], ' ');
  const int bytes_per_element = elementBytes(fields["ElementType"]);
  if (!dims || bytes_per_element == 0) return {};
  double expected = bytes_per_element;
  for (double d : *dims) expected *= d;
  if (fields.count("ElementNumberOfChannels"))
    expected *= std::max(1.0, std::atof(fields["ElementNumberOfChannels"].c_str()));

  // The voxel data: after the header (LOCAL) or in the file ElementDataFile names.
  const std::string& source = fields["ElementDataFile"];
  std::ifstream external;
  std::istream* data = &in;
  std::filesystem::path data_path = path;
  if (source != "LOCAL") {
    if (source.find('%') != std::string::npos || source == "LIST") return {};  // one file per slice: ITK checks each
    data_path = path.parent_path() / source;
    external.open(data_path, std::ios::binary);
    if (!external) return badInput(name + ": its data file '" + source + "' is missing");
    data = &external;
  }
  double available = 0;
  if (toLower(fields["CompressedData"]) == "true") {
    const int64_t inflated = inflatedSize(*data);
    if (inflated < 0) return badInput(name + ": truncated or corrupt compressed voxel data");
    available = static_cast<double>(inflated);
  } else {
    std::error_code ec;
    const double size = static_cast<double>(std::filesystem::file_size(data_path, ec));
    const std::streamoff header_end = source == "LOCAL" ? static_cast<std::streamoff>(in.tellg()) : 0;
    available = header_end < 0 ? 0.0 : size - static_cast<double>(header_end);
  }
  if (available < expected)
    return badInput(name + ": truncated: holds " + countText(available) +
                    " bytes of voxel data where its header needs " + countText(expected));
  return {};
}

}  // namespace osteon::io
