#pragma once
// Reading CT volumes (DICOM series, NIfTI, NRRD, MetaImage) and writing them.
// All geometry is kept: spacing, origin and direction, in LPS millimetres as in ITK.
// Every function here is reentrant: separate files may be read on separate threads.
// Nothing is written in place: an error leaves no file behind.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Progress.h"
#include "common/Volume.h"

namespace osteon::io {

struct ReadOptions {
  // A header that claims more voxels than this is refused before anything is
  // allocated. Default 400 M voxels (800 MB as int16 HU).
  int64_t max_voxels = 400'000'000;
  // DICOM: largest allowed deviation of a slice gap from the median gap, as a
  // fraction of the median; a larger one means missing or misplaced slices.
  double slice_gap_tolerance = 0.05;
  // DICOM: the SeriesInstanceUID to read from a folder with several series;
  // empty = the series with the most slices.
  std::string series_uid;
  ProgressFn progress;
};

// max_voxels below 1 or a slice_gap_tolerance outside [0, 1] is refused, by
// the parameter's name (the ranges config/osteon.yaml's io.* keys have).
Status validate(const ReadOptions& options);

struct DicomSeriesSummary {
  std::string uid;          // SeriesInstanceUID (0020,000E), or "geometry-N" for files without one
  std::string grouped_by;   // how its files were gathered, in words
  std::string description;  // SeriesDescription (0008,103E), may be empty
  std::string modality;     // Modality (0008,0060)
  int64_t slice_count = 0;
  int64_t rows = 0, columns = 0;
};

struct LoadedCt {
  CtVolume volume;                         // HU, rescale slope and intercept applied
  std::string format;                      // "DICOM", "NRRD", "NIfTI" or "MetaImage"
  std::string modality;                    // from DICOM; empty for other formats
  std::vector<DicomSeriesSummary> series;  // every series found in a DICOM folder
  std::string series_uid;                  // the one read
  std::string series_grouping;             // how its files were gathered (DicomSeriesSummary::grouped_by)
  std::vector<std::string> warnings;       // things the user should know; reading succeeded
};

// Reads a CT volume from a DICOM folder or a .nii, .nii.gz, .nrrd, .nhdr, .mha or
// .mhd file. Values are rounded to int16 HU. Errors name the path and the problem;
// options outside validate()'s ranges are refused before the file is opened.
Expected<LoadedCt> readCtVolume(const std::filesystem::path& path, const ReadOptions& options = {});

// Lists the DICOM series in a folder (not its subfolders), largest first.
Expected<std::vector<DicomSeriesSummary>> listDicomSeries(const std::filesystem::path& folder);

// Writes a CT volume as .nrrd, .nii, .nii.gz or .mha (compressed where the format
// allows), through a temporary file renamed into place when complete.
Status writeCtVolume(const CtVolume& volume, const std::filesystem::path& path);

}  // namespace osteon::io
