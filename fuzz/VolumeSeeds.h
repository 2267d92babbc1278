#pragma once
// The seeds of the volume-check fuzz targets, made here rather than committed:
// an 8 × 8 explicit-little-endian CT slice (and one with a nested sequence), a
// 4 × 4 × 4 NIfTI-1 file, and a MetaImage with its data local. Standard library
// only: the clang fuzz build (scripts/fuzz.sh) and the test that checks the seeds
// (tests/fuzz/FuzzSeedsTest.cpp) both call it.

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace osteon::fuzz {

namespace detail {

inline std::string le16(uint16_t v) { return std::string{char(v & 0xff), char(v >> 8)}; }
inline std::string le32(uint32_t v) { return le16(uint16_t(v & 0xffff)) + le16(uint16_t(v >> 16)); }

// One explicit-VR little-endian element; text values padded to even length.
inline std::string element(uint16_t group, uint16_t number, const char* vr, std::string value) {
  if (value.size() % 2) value += std::string(vr) == "UI" ? '\0' : ' ';
  const std::string head = le16(group) + le16(number) + vr;
  const bool long_length = std::string(vr) == "OB" || std::string(vr) == "OW" || std::string(vr) == "SQ";
  return head + (long_length ? le16(0) + le32(uint32_t(value.size())) : le16(uint16_t(value.size()))) + value;
}

inline void write(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace detail

// Writes ROOT/dicom_probe/, ROOT/nifti_check/ and ROOT/metaimage_check/.
inline void writeVolumeSeeds(const std::filesystem::path& root) {
  using detail::element, detail::le16, detail::le32;
  const std::string ct = "1.2.840.10008.5.1.4.1.1.2";
  std::string meta = element(2, 1, "OB", std::string("\0\1", 2)) + element(2, 2, "UI", ct) +
                     element(2, 3, "UI", "1.2.3.4.5.6") + element(2, 0x10, "UI", "1.2.840.10008.1.2.1");
  meta = element(2, 0, "UL", le32(uint32_t(meta.size()))) + meta;
  std::string pixels;
  for (int i = 0; i < 64; ++i) pixels += le16(uint16_t(i));
  const std::string dataset =
      element(8, 0x16, "UI", ct) + element(8, 0x18, "UI", "1.2.3.4.5.6") + element(8, 0x60, "CS", "CT") +
      element(0x20, 0x32, "DS", "0\\0\\0") + element(0x20, 0x37, "DS", "1\\0\\0\\0\\1\\0") +
      element(0x28, 2, "US", le16(1)) + element(0x28, 4, "CS", "MONOCHROME2") + element(0x28, 0x10, "US", le16(8)) +
      element(0x28, 0x11, "US", le16(8)) + element(0x28, 0x30, "DS", "0.5\\0.5") +
      element(0x28, 0x100, "US", le16(16)) + element(0x28, 0x101, "US", le16(12)) +
      element(0x28, 0x102, "US", le16(11)) + element(0x28, 0x103, "US", le16(1)) +
      element(0x28, 0x1052, "DS", "-1024") + element(0x28, 0x1053, "DS", "1") + element(0x7fe0, 0x10, "OW", pixels);
  const std::string preamble = std::string(128, '\0') + "DICM" + meta;
  // A sequence of undefined length holding one item of undefined length.
  const std::string sequence = le16(8) + le16(0x1140) + "SQ" + le16(0) + le32(0xffffffff) + le16(0xfffe) +
                               le16(0xe000) + le32(0xffffffff) + element(8, 0x1150, "UI", "1.2.3") + le16(0xfffe) +
                               le16(0xe00d) + le32(0) + le16(0xfffe) + le16(0xe0dd) + le32(0);
  detail::write(root / "dicom_probe" / "ct-8x8.dcm", preamble + dataset);
  detail::write(root / "dicom_probe" / "with-sequence.dcm", preamble + sequence + dataset);

  std::string nifti(352, '\0');
  const auto put16 = [&](size_t at, int16_t v) { std::memcpy(&nifti[at], &v, 2); };
  const auto putf = [&](size_t at, float v) { std::memcpy(&nifti[at], &v, 4); };
  const int32_t header_size = 348;
  std::memcpy(&nifti[0], &header_size, 4);
  put16(40, 3);
  for (size_t d = 0; d < 3; ++d) put16(42 + 2 * d, 4);
  put16(70, 4);  // int16
  put16(72, 16);
  for (size_t d = 0; d < 4; ++d) putf(76 + 4 * d, 1.0f);
  putf(108, 352);
  std::memcpy(&nifti[344], "n+1", 4);
  detail::write(root / "nifti_check" / "ct-4x4x4.nii", nifti + pixels);  // 4 × 4 × 4 int16: 128 bytes

  detail::write(root / "metaimage_check" / "ct-local.mha",
                "ObjectType = Image\nNDims = 3\nDimSize = 4 4 2\nElementType = MET_SHORT\n"
                "ElementSpacing = 0.5 0.5 1\nElementDataFile = LOCAL\n" +
                    pixels);
}

}  // namespace osteon::fuzz
