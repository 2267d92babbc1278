#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <zlib.h>

#include "common/Text.h"
#include "io/PayloadChecks.h"

namespace osteon::io {
namespace {

int elementBytes(const std::string& type) {
  static const std::map<std::string, int> kSizes = {
      {"MET_CHAR", 1},  {"MET_UCHAR", 1}, {"MET_SHORT", 2},     {"MET_USHORT", 2},     {"MET_INT", 4},
      {"MET_UINT", 4},  {"MET_LONG", 4},  {"MET_ULONG", 4},     {"MET_LONG_LONG", 8},  {"MET_ULONG_LONG", 8},
      {"MET_FLOAT", 4}, {"MET_DOUBLE", 8}};
  const auto it = kSizes.find(type);
  return it == kSizes.end() ? 0 : it->second;
}

// Inflates a zlib stream and returns the number of bytes it decodes to, or -1
// when the stream is cut short or corrupt.
int64_t inflatedSize(const std::string& compressed) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return -1;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  z.avail_in = static_cast<uInt>(compressed.size());
  std::vector<unsigned char> out(1 << 20);
  int64_t total = 0;
  int code = Z_OK;
  while (code == Z_OK) {
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
    code = inflate(&z, Z_NO_FLUSH);
    total += static_cast<int64_t>(out.size() - z.avail_out);
    if (code == Z_BUF_ERROR) break;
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
  if (fields.count("ElementNumberOfChannels")) expected *= std::max(1.0, std::atof(fields["ElementNumberOfChannels"].c_str()));

  std::string data;
  const std::string& source = fields["ElementDataFile"];
  if (source == "LOCAL") {
    std::ostringstream rest;
    rest << in.rdbuf();
    data = rest.str();
  } else if (source.find('%') == std::string::npos && source != "LIST") {
    std::ifstream external(path.parent_path() / source, std::ios::binary);
    if (!external) return badInput(name + ": its data file '" + source + "' is missing");
    std::ostringstream rest;
    rest << external.rdbuf();
    data = rest.str();
  } else {
    return {};  // slice-per-file layouts: ITK checks each file as it opens it
  }
  const bool compressed = toLower(fields["CompressedData"]) == "true";
  const double available = compressed ? static_cast<double>(inflatedSize(data)) : static_cast<double>(data.size());
  if (compressed && available < 0) return badInput(name + ": truncated or corrupt compressed voxel data");
  if (available < expected)
    return badInput(name + ": truncated: holds " + std::to_string(static_cast<int64_t>(available)) +
                    " bytes of voxel data where its header needs " + std::to_string(static_cast<int64_t>(expected)));
  return {};
}

}  // namespace osteon::io
