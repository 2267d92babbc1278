// DICOM series: GDCM scans the headers (no pixel data), we group the files by
// series, order the slices by their position along the slice normal (never by file
// name) and validate them; then ITK's GDCMImageIO decodes each slice, with the
// rescale slope and intercept applied, into HU.

#include "detail/DicomSeries.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <gdcmDirectory.h>
#include <gdcmScanner.h>
#include <gdcmTag.h>
#include <gdcmTrace.h>
#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageFileReader.h>

#include "common/Text.h"
#include "detail/DicomIntegrity.h"
#include "detail/LibraryMessages.h"

namespace osteon::io {
namespace {

const gdcm::Tag kSeriesUid(0x0020, 0x000e);
const gdcm::Tag kSeriesDescription(0x0008, 0x103e);
const gdcm::Tag kModality(0x0008, 0x0060);
const gdcm::Tag kImagePosition(0x0020, 0x0032);
const gdcm::Tag kImageOrientation(0x0020, 0x0037);
const gdcm::Tag kRows(0x0028, 0x0010);
const gdcm::Tag kColumns(0x0028, 0x0011);
const gdcm::Tag kPixelSpacing(0x0028, 0x0030);
const gdcm::Tag kNumberOfFrames(0x0028, 0x0008);
const gdcm::Tag kFrameOfReferenceUid(0x0020, 0x0052);

// Gantry tilt above this is refused: the slices are not stacked along their normal.
constexpr double kMaxTiltDegrees = 0.5;

struct SliceHeader {
  std::filesystem::path file;
  Vec3 position{};       // ImagePositionPatient, LPS mm
  Vec3 row_direction{};  // direction of increasing column index
  Vec3 column_direction{};
  double row_spacing = 0, column_spacing = 0;  // PixelSpacing: between rows, between columns
  int64_t rows = 0, columns = 0;
  double along_normal = 0;  // position projected on the slice normal
};

struct FolderScan {
  std::map<std::string, std::vector<std::filesystem::path>> files_by_series;
  std::map<std::string, DicomSeriesSummary> summaries;
  std::map<std::string, std::string> geometry_ids;  // geometry key → "geometry-N"
  int64_t ignored_files = 0;
  gdcm::Scanner scanner;
};

bool hasDicomExtension(const std::filesystem::path& p) {
  const std::string ext = toLower(p.extension().string());
  return ext == ".dcm" || ext == ".dicom" || ext == ".ima";
}

std::string valueOf(const gdcm::Scanner& scanner, const std::string& file, const gdcm::Tag& tag) {
  const char* v = scanner.GetValue(file.c_str(), tag);
  return v ? trim(v) : std::string();
}

// What the slices of one series share: frame of reference, orientation, pixel
// spacing and size. The position along the normal then orders them.
std::string geometryKey(const gdcm::Scanner& scanner, const std::string& file) {
  const std::string frame = valueOf(scanner, file, kFrameOfReferenceUid);
  return "frame of reference " + (frame.empty() ? std::string("none") : frame) + ", orientation " +
         valueOf(scanner, file, kImageOrientation) + ", pixel spacing " + valueOf(scanner, file, kPixelSpacing) + ", " +
         valueOf(scanner, file, kColumns) + "x" + valueOf(scanner, file, kRows);
}

Status scanFolder(const std::filesystem::path& folder, FolderScan& scan) {
  const std::string name = folder.string();
  gdcm::Directory directory;
  directory.Load(name, false);
  gdcm::Directory::FilenamesType files = directory.GetFilenames();
  if (files.empty()) return badInput(name + ": folder is empty");
  std::sort(files.begin(), files.end());
  // GDCM reports through its own trace output; we report through our errors.
  gdcm::Trace::WarningOff();
  gdcm::Trace::ErrorOff();
  itk::Object::GlobalWarningDisplayOff();

  // Only structurally sound DICOM files reach GDCM (see DicomIntegrity.h). A
  // broken file that claims to be DICOM fails the read; anything else (LICENSE.txt,
  // thumbnails) is left out.
  gdcm::Directory::FilenamesType dicom_files;
  for (const std::string& file : files) {
    auto probe = probeDicomFile(file);
    if (!probe) return probe.error();
    if (*probe == DicomProbe::WellFormed) {
      dicom_files.push_back(file);
    } else if (*probe == DicomProbe::NotDicom && hasDicomExtension(file)) {
      return badInput(file + ": not a DICOM file (no 'DICM' marker at byte 128): corrupt or truncated");
    } else {
      ++scan.ignored_files;
    }
  }
  for (const gdcm::Tag& t : {kSeriesUid, kSeriesDescription, kModality, kImagePosition, kImageOrientation, kRows,
                             kColumns, kPixelSpacing, kNumberOfFrames, kFrameOfReferenceUid})
    scan.scanner.AddTag(t);
  if (!dicom_files.empty() && !scan.scanner.Scan(dicom_files))
    return internalError(name + ": scanning the DICOM headers failed");

  for (const std::string& file : dicom_files) {
    const std::filesystem::path p(file);
    const bool readable = scan.scanner.IsKey(file.c_str());
    if (!readable) return badInput(file + ": corrupt DICOM file (its header cannot be parsed)");
    std::string uid = valueOf(scan.scanner, file, kSeriesUid);
    std::string grouped_by = "SeriesInstanceUID";
    if (uid.empty()) {
      // Anonymisers blank or remove the UIDs; an image without one joins the images
      // of the same geometry. A file without Rows is no image (DICOMDIR, a report).
      if (valueOf(scan.scanner, file, kRows).empty()) {
        ++scan.ignored_files;
        continue;
      }
      const std::string geometry = geometryKey(scan.scanner, file);
      auto [it, fresh] = scan.geometry_ids.try_emplace(geometry, "");
      if (fresh) it->second = "geometry-" + std::to_string(scan.geometry_ids.size());
      uid = it->second;
      grouped_by = "geometry, no SeriesInstanceUID (" + geometry + ")";
    }
    scan.files_by_series[uid].push_back(p);
    DicomSeriesSummary& s = scan.summaries[uid];
    if (s.slice_count == 0) {
      s.uid = uid;
      s.grouped_by = grouped_by;
      s.description = valueOf(scan.scanner, file, kSeriesDescription);
      s.modality = valueOf(scan.scanner, file, kModality);
      s.rows = std::atoll(valueOf(scan.scanner, file, kRows).c_str());
      s.columns = std::atoll(valueOf(scan.scanner, file, kColumns).c_str());
    }
    ++s.slice_count;
  }
  if (scan.files_by_series.empty())
    return badInput(name + ": no DICOM image files in this folder (" + std::to_string(files.size()) +
                    " files looked at)");
  return {};
}

std::vector<DicomSeriesSummary> sortedSummaries(const FolderScan& scan) {
  std::vector<DicomSeriesSummary> out;
  for (const auto& [uid, s] : scan.summaries) out.push_back(s);
  std::stable_sort(out.begin(), out.end(), [](const DicomSeriesSummary& a, const DicomSeriesSummary& b) {
    return a.slice_count > b.slice_count;
  });
  return out;
}

Expected<SliceHeader> parseSliceHeader(const gdcm::Scanner& scanner, const std::filesystem::path& file) {
  const std::string f = file.string();
  SliceHeader h;
  h.file = file;
  auto numbers = [&](const gdcm::Tag& tag, size_t count, const char* what) -> Expected<std::vector<double>> {
    const std::string text = valueOf(scanner, f, tag);
    if (text.empty()) return badInput(f + ": missing " + what);
    auto values = parseNumbers(text, '\\');
    if (!values || values->size() != count) return badInput(f + ": malformed " + what + " '" + text + "'");
    return *values;
  };
  auto position = numbers(kImagePosition, 3, "ImagePositionPatient (0020,0032)");
  if (!position) return position.error();
  auto orientation = numbers(kImageOrientation, 6, "ImageOrientationPatient (0020,0037)");
  if (!orientation) return orientation.error();
  auto spacing = numbers(kPixelSpacing, 2, "PixelSpacing (0028,0030)");
  if (!spacing) return spacing.error();
  const std::vector<double>& o = *orientation;
  h.position = {(*position)[0], (*position)[1], (*position)[2]};
  h.row_direction = {o[0], o[1], o[2]};
  h.column_direction = {o[3], o[4], o[5]};
  if (std::abs(norm(h.row_direction) - 1) > 1e-3 || std::abs(norm(h.column_direction) - 1) > 1e-3 ||
      std::abs(dot(h.row_direction, h.column_direction)) > 1e-3)
    return badInput(f + ": ImageOrientationPatient is not two orthonormal directions");
  h.row_direction = normalized(h.row_direction);
  h.column_direction = normalized(h.column_direction);
  h.row_spacing = (*spacing)[0];
  h.column_spacing = (*spacing)[1];
  if (!(h.row_spacing > 0) || !(h.column_spacing > 0))
    return badInput(f + ": PixelSpacing is " + valueOf(scanner, f, kPixelSpacing) + " mm; it must be positive");
  h.rows = std::atoll(valueOf(scanner, f, kRows).c_str());
  h.columns = std::atoll(valueOf(scanner, f, kColumns).c_str());
  if (h.rows <= 0 || h.columns <= 0) return badInput(f + ": missing or zero Rows/Columns");
  const std::string frames = valueOf(scanner, f, kNumberOfFrames);
  if (!frames.empty() && std::atoll(frames.c_str()) > 1)
    return badInput(f + ": multi-frame DICOM (" + frames + " frames) is not supported; export single slices");
  return h;
}

std::string fileName(const std::filesystem::path& p) { return p.filename().string(); }

// Orders the slices along their normal and checks that they form one regular grid.
Expected<VolumeGeometry> orderAndValidate(const std::filesystem::path& folder, std::vector<SliceHeader>& slices,
                                          const ReadOptions& options) {
  const std::string name = folder.string();
  const SliceHeader& first = slices.front();
  const Vec3 normal = normalized(cross(first.row_direction, first.column_direction));
  for (SliceHeader& s : slices) {
    if (s.rows != first.rows || s.columns != first.columns)
      return badInput(name + ": slices of mixed size: " + fileName(first.file) + " is " +
                      std::to_string(first.columns) + "x" + std::to_string(first.rows) + ", " + fileName(s.file) +
                      " is " + std::to_string(s.columns) + "x" + std::to_string(s.rows));
    if (std::abs(s.row_spacing - first.row_spacing) > 1e-3 * first.row_spacing ||
        std::abs(s.column_spacing - first.column_spacing) > 1e-3 * first.column_spacing) {
      std::ostringstream m;
      m << name << ": slices of mixed pixel spacing: " << fileName(first.file) << " has " << first.column_spacing << "x"
        << first.row_spacing << " mm, " << fileName(s.file) << " has " << s.column_spacing << "x" << s.row_spacing
        << " mm";
      return badInput(m.str());
    }
    if (norm(s.row_direction - first.row_direction) > 1e-3 || norm(s.column_direction - first.column_direction) > 1e-3)
      return badInput(name + ": slices of mixed orientation: " + fileName(first.file) + " and " + fileName(s.file));
    s.along_normal = dot(s.position, normal);
  }
  std::sort(slices.begin(), slices.end(),
            [](const SliceHeader& a, const SliceHeader& b) { return a.along_normal < b.along_normal; });

  for (size_t i = 1; i < slices.size(); ++i) {
    const Vec3 step = slices[i].position - slices[i - 1].position;
    const double along = dot(step, normal);
    const double sideways = norm(step - along * normal);
    const double degrees = std::atan2(sideways, std::abs(along)) * 180.0 / 3.14159265358979323846;
    if (along > 1e-3 && degrees > kMaxTiltDegrees) {
      std::ostringstream m;
      m.precision(3);
      m << name << ": gantry tilt: " << fileName(slices[i].file) << " lies " << sideways << " mm sideways of "
        << fileName(slices[i - 1].file) << " for " << along << " mm along the slice normal (" << degrees
        << " degrees); resample the series onto an orthogonal grid first (e.g. 3D Slicer's acquisition "
           "geometry regularization)";
      return badInput(m.str());
    }
  }

  double gap = 1.0;
  if (slices.size() > 1) {
    std::vector<double> gaps;
    for (size_t i = 1; i < slices.size(); ++i) gaps.push_back(slices[i].along_normal - slices[i - 1].along_normal);
    std::vector<double> sorted_gaps = gaps;
    std::nth_element(sorted_gaps.begin(), sorted_gaps.begin() + sorted_gaps.size() / 2, sorted_gaps.end());
    gap = sorted_gaps[sorted_gaps.size() / 2];
    for (size_t i = 0; i < gaps.size(); ++i) {
      if (gaps[i] < 1e-3 || gaps[i] < 0.01 * gap) {
        std::ostringstream m;
        m << name << ": duplicate slice position " << slices[i].along_normal << " mm in " << fileName(slices[i].file)
          << " and " << fileName(slices[i + 1].file);
        return badInput(m.str());
      }
    }
    for (size_t i = 0; i < gaps.size(); ++i) {
      if (std::abs(gaps[i] - gap) > options.slice_gap_tolerance * gap) {
        std::ostringstream m;
        m << name << ": uneven slice spacing: " << gaps[i] << " mm between " << fileName(slices[i].file) << " and "
          << fileName(slices[i + 1].file) << " where the others are " << gap << " mm (missing slices?)";
        return badInput(m.str());
      }
    }
  }

  VolumeGeometry g;
  g.size = {first.columns, first.rows, static_cast<int64_t>(slices.size())};
  g.spacing_mm = {first.column_spacing, first.row_spacing, gap};
  g.origin_lps_mm = slices.front().position;
  for (int r = 0; r < 3; ++r) {
    g.direction[r][0] = first.row_direction[r];
    g.direction[r][1] = first.column_direction[r];
    g.direction[r][2] = normal[r];
  }
  return g;
}

// Decodes one slice into `out` (columns × rows HU values).
Status readSlice(const SliceHeader& slice, int16_t* out) {
  using SliceImage = itk::Image<float, 2>;
  auto reader = itk::ImageFileReader<SliceImage>::New();
  reader->SetImageIO(itk::GDCMImageIO::New());
  reader->SetFileName(slice.file.string());
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    return badInput(slice.file.string() +
                    ": cannot decode the pixel data (corrupt, or an unsupported "
                    "compression): " +
                    mostSpecificLine(e.GetDescription()));
  }
  const SliceImage* image = reader->GetOutput();
  const auto size = image->GetLargestPossibleRegion().GetSize();
  if (static_cast<int64_t>(size[0]) != slice.columns || static_cast<int64_t>(size[1]) != slice.rows)
    return badInput(slice.file.string() + ": pixel data does not match its Rows/Columns");
  const float* pixels = image->GetBufferPointer();
  const size_t n = static_cast<size_t>(slice.columns * slice.rows);
  for (size_t i = 0; i < n; ++i) {
    const float hu = std::nearbyint(pixels[i]);
    out[i] = static_cast<int16_t>(std::clamp(hu, -32768.0f, 32767.0f));
  }
  return {};
}

}  // namespace

Expected<std::vector<DicomSeriesSummary>> listDicomSeries(const std::filesystem::path& folder) {
  FolderScan scan;
  if (Status s = scanFolder(folder, scan); !s) return s.error();
  return sortedSummaries(scan);
}

Expected<LoadedCt> readDicomFolder(const std::filesystem::path& folder, const ReadOptions& options) {
  const std::string name = folder.string();
  FolderScan scan;
  report(options.progress, "scanning DICOM headers", 0.0);
  if (Status s = scanFolder(folder, scan); !s) return s.error();

  LoadedCt loaded;
  loaded.format = "DICOM";
  loaded.series = sortedSummaries(scan);
  std::string uid = options.series_uid.empty() ? loaded.series.front().uid : options.series_uid;
  if (!scan.files_by_series.count(uid)) {
    std::string available;
    for (const DicomSeriesSummary& s : loaded.series)
      available += (available.empty() ? "" : ", ") + s.uid + " (" + std::to_string(s.slice_count) + " slices)";
    return badInput(name + ": no series with UID " + uid + "; the folder holds " + available);
  }
  if (loaded.series.size() > 1 && options.series_uid.empty())
    loaded.warnings.push_back(name + ": holds " + std::to_string(loaded.series.size()) +
                              " series; reading the largest, " + uid + " (choose another with --series UID)");
  if (scan.ignored_files > 0)
    loaded.warnings.push_back(name + ": left out " + std::to_string(scan.ignored_files) +
                              " file(s) that are not DICOM images");
  const DicomSeriesSummary& summary = scan.summaries.at(uid);
  loaded.modality = summary.modality;
  loaded.series_uid = uid;
  loaded.series_grouping = summary.grouped_by;
  if (toLower(summary.modality) != "ct")
    loaded.warnings.push_back(name + ": modality is '" + summary.modality +
                              "', not CT: values may not be Hounsfield units");

  std::vector<SliceHeader> slices;
  for (const std::filesystem::path& file : scan.files_by_series.at(uid)) {
    auto header = parseSliceHeader(scan.scanner, file);
    if (!header) return header.error();
    slices.push_back(std::move(*header));
  }
  const double voxels = static_cast<double>(slices.front().rows) * static_cast<double>(slices.front().columns) *
                        static_cast<double>(slices.size());
  if (voxels > static_cast<double>(options.max_voxels))
    return badInput(name + ": series claims " + std::to_string(static_cast<int64_t>(voxels)) +
                    " voxels, more than the limit of " + std::to_string(options.max_voxels) + " (io.max_voxels)");
  auto geometry = orderAndValidate(folder, slices, options);
  if (!geometry) return geometry.error();

  loaded.volume = CtVolume(*geometry);
  const size_t slice_voxels = static_cast<size_t>(geometry->size[0] * geometry->size[1]);
  std::atomic<size_t> next{0}, done{0};
  std::mutex mutex;
  Status failure;
  auto worker = [&] {
    for (size_t k; (k = next++) < slices.size();) {
      Status s = readSlice(slices[k], loaded.volume.voxels.data() + k * slice_voxels);
      std::lock_guard<std::mutex> lock(mutex);
      if (!s && failure) failure = s;
      report(options.progress, "reading DICOM slices", static_cast<double>(++done) / slices.size());
    }
  };
  const unsigned thread_count = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < thread_count; ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (!failure) return failure.error();
  return loaded;
}

}  // namespace osteon::io
