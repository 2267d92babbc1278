#pragma once
// Small DICOM CT slices written with GDCM, for reader tests.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/Vec3.h"

namespace osteon::test {

struct DicomSliceSpec {
  int rows = 6, columns = 8;
  Vec3 position{0, 0, 0};                               // ImagePositionPatient, mm
  std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};  // row direction, column direction
  double row_spacing = 0.5, column_spacing = 0.75;      // PixelSpacing, mm
  double slope = 1.0, intercept = -1024.0;
  std::string modality = "CT";
  std::string series_uid = "1.2.826.0.1.3680043.9.7777.1";
  std::vector<int16_t> stored;  // rows × columns stored values, row by row; empty = zeros
  bool jpeg2000_lossless = false;
};

void writeDicomSlice(const std::filesystem::path& path, const DicomSliceSpec& spec);

// A DICOM file that is not an image: a basic text structured report (no Rows, no
// pixel data), as found beside image series.
void writeDicomReport(const std::filesystem::path& path);

// Replaces one tag's value in an existing file, e.g. (0x0028, 0x0030) "0\0".
void overrideDicomTag(const std::filesystem::path& path, uint16_t group, uint16_t element, const std::string& value);

// What an anonymiser does to a file's identifiers: the Study, Series, SOP Instance
// (and its meta-header copy) and Frame of Reference UIDs removed, or left present
// but empty.
enum class UidTreatment { Removed, Blank };
void anonymiseDicomUids(const std::filesystem::path& path, UidTreatment treatment);

// Cuts a file to `fraction` of its length.
void truncateFile(const std::filesystem::path& path, double fraction);

}  // namespace osteon::test
