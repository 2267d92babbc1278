#pragma once
// Module-internal: a bounded walk over a DICOM Part 10 file's element structure,
// run before GDCM parses it. Debian's GDCM is built with assertions, and a file
// cut short in the wrong place aborts the process inside GDCM; this walk finds
// such files first so they are reported, not crashed on.

#include <filesystem>

#include "common/Expected.h"

namespace osteon::io {

enum class DicomProbe { NotDicom, NoImage, WellFormed };

// NotDicom: no "DICM" magic at byte 128 (a text file, a thumbnail). NoImage: a
// sound DICOM file that is not an image (DICOMDIR, a report). WellFormed: every
// element's length fits in the file, nested sequences are closed, and there is
// pixel data. An error names the file and where it breaks: a truncated or corrupt
// file, including an image (an image storage class, or Rows) cut exactly between
// two elements before its pixels.
Expected<DicomProbe> probeDicomFile(const std::filesystem::path& path);

}  // namespace osteon::io
