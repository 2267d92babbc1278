// ITK-backed reading and writing of NRRD, NIfTI and MetaImage files. The only
// translation unit of core/io, with DicomSeries.cpp, that includes ITK.

#include "detail/ImageFiles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImportImageFilter.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

#include "common/AtomicFile.h"
#include "common/Text.h"
#include "detail/LibraryMessages.h"
#include "detail/PayloadChecks.h"

namespace osteon::io {
namespace {

std::string describe(const itk::ExceptionObject& e) { return mostSpecificLine(e.GetDescription()); }

itk::ImageIOBase::Pointer makeImageIO(ImageFormat format) {
  switch (format) {
    case ImageFormat::Nrrd:
      return itk::NrrdImageIO::New().GetPointer();
    case ImageFormat::Nifti:
      return itk::NiftiImageIO::New().GetPointer();
    case ImageFormat::MetaImage:
      return itk::MetaImageIO::New().GetPointer();
  }
  return nullptr;
}

MetaData readMetaData(const itk::MetaDataDictionary& dictionary) {
  MetaData out;
  for (const std::string& key : dictionary.GetKeys()) {
    std::string value;
    if (itk::ExposeMetaData<std::string>(dictionary, key, value)) out[key] = value;
  }
  return out;
}

// Reads the header only, and checks what can be checked before voxels are allocated.
Expected<std::pair<itk::ImageIOBase::Pointer, VolumeGeometry>> readHeader(const std::filesystem::path& path,
                                                                          int64_t max_voxels) {
  const std::string name = path.string();
  auto format = imageFormatOf(path, false);
  if (!format) return format.error();
  itk::Object::GlobalWarningDisplayOff();  // problems come back as our errors, not on stderr
  if (*format == ImageFormat::Nifti)
    if (Status s = checkNiftiFile(path); !s) return s.error();
  if (*format == ImageFormat::MetaImage)
    if (Status s = checkMetaImageFile(path); !s) return s.error();
  itk::ImageIOBase::Pointer io = makeImageIO(*format);
  if (!io->CanReadFile(name.c_str()))
    return badInput(name + ": not a readable " + formatName(*format) + " file (corrupt or wrong format)");
  io->SetFileName(name);
  try {
    io->ReadImageInformation();
  } catch (const itk::ExceptionObject& e) {
    return badInput(name + ": cannot read the header: " + describe(e));
  }
  const unsigned dims = io->GetNumberOfDimensions();
  if (io->GetNumberOfComponents() != 1)
    return badInput(name + ": has " + std::to_string(io->GetNumberOfComponents()) +
                    " values per voxel (layers or channels); expected one");
  if (dims < 2) return badInput(name + ": is " + std::to_string(dims) + "-dimensional; expected a 3D volume");
  for (unsigned d = 3; d < dims; ++d)
    if (io->GetDimensions(d) != 1)
      return badInput(name + ": is " + std::to_string(dims) + "-dimensional; expected a 3D volume");

  VolumeGeometry g;
  double voxels = 1;
  for (unsigned a = 0; a < 3; ++a) {
    const bool has_axis = a < dims;
    g.size[a] = has_axis ? static_cast<int64_t>(io->GetDimensions(a)) : 1;
    g.spacing_mm[a] = has_axis ? io->GetSpacing(a) : 1.0;
    g.origin_lps_mm[a] = has_axis ? io->GetOrigin(a) : 0.0;
    voxels *= static_cast<double>(g.size[a]);
    if (g.size[a] <= 0) return badInput(name + ": axis " + std::to_string(a) + " has no voxels");
    if (!(g.spacing_mm[a] > 0) || !std::isfinite(g.spacing_mm[a]))
      return badInput(name + ": spacing along axis " + std::to_string(a) + " is " + std::to_string(g.spacing_mm[a]) +
                      " mm; it must be positive");
  }
  for (unsigned c = 0; c < 3; ++c) {
    if (c >= dims) continue;
    const std::vector<double> axis = io->GetDirection(c);
    for (unsigned r = 0; r < 3; ++r) g.direction[r][c] = r < axis.size() ? axis[r] : 0.0;
  }
  if (dims == 2) g.direction[2][2] = 1.0;
  if (voxels > static_cast<double>(max_voxels))
    return badInput(name + ": header claims " + std::to_string(static_cast<int64_t>(voxels)) +
                    " voxels, more than the limit of " + std::to_string(max_voxels) + " (io.max_voxels)");
  return std::make_pair(io, g);
}

template <class TOut, class TRead>
Expected<ImageFileContents> readAs(const std::filesystem::path& path, itk::ImageIOBase::Pointer io,
                                   const VolumeGeometry& geometry, std::vector<TOut>& voxels) {
  using ImageType = itk::Image<TRead, 3>;
  auto reader = itk::ImageFileReader<ImageType>::New();
  reader->SetFileName(path.string());
  reader->SetImageIO(io);
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    return badInput(path.string() + ": cannot read the voxel data (truncated or corrupt?): " + describe(e));
  } catch (const std::bad_alloc&) {
    return internalError(path.string() + ": out of memory reading the voxel data");
  }
  typename ImageType::Pointer image = reader->GetOutput();
  const size_t n = static_cast<size_t>(geometry.voxelCount());
  const TRead* buffer = image->GetBufferPointer();
  ImageFileContents contents{geometry, readMetaData(io->GetMetaDataDictionary()), 0};
  voxels.resize(n);
  if constexpr (std::is_same_v<TOut, TRead>) {
    std::copy(buffer, buffer + n, voxels.begin());
  } else {
    constexpr double lo = std::numeric_limits<TOut>::min();
    constexpr double hi = std::numeric_limits<TOut>::max();
    for (size_t i = 0; i < n; ++i) {
      double v = std::nearbyint(static_cast<double>(buffer[i]));
      if (!(v >= lo && v <= hi)) {
        ++contents.clamped;
        v = std::isnan(v) ? 0.0 : std::clamp(v, lo, hi);
      }
      voxels[i] = static_cast<TOut>(v);
    }
  }
  return contents;
}

template <class TOut>
Expected<ImageFileContents> readImage(const std::filesystem::path& path, int64_t max_voxels,
                                      std::vector<TOut>& voxels) {
  auto header = readHeader(path, max_voxels);
  if (!header) return header.error();
  auto [io, geometry] = *header;
  using Component = itk::IOComponentEnum;
  const Component type = io->GetComponentType();
  // Read losslessly-representable types directly; everything else through double,
  // rounded and clamped, so nothing wraps around.
  const bool direct = std::is_same_v<TOut, int16_t>
                          ? (type == Component::SHORT || type == Component::CHAR || type == Component::UCHAR)
                          : (type == Component::UCHAR);
  if (direct) return readAs<TOut, TOut>(path, io, geometry, voxels);
  return readAs<TOut, double>(path, io, geometry, voxels);
}

template <class T>
Status writeImage(const Volume<T>& volume, const MetaData& metadata, const std::filesystem::path& path) {
  auto format = imageFormatOf(path, true);
  if (!format) return format.error();
  if (Status s = prepareOutputFolder(path); !s) return s;
  const VolumeGeometry& g = volume.geometry;
  using ImageType = itk::Image<T, 3>;
  auto image = ImageType::New();
  typename ImageType::RegionType region;
  typename ImageType::SpacingType spacing;
  typename ImageType::PointType origin;
  typename ImageType::DirectionType direction;
  for (unsigned a = 0; a < 3; ++a) {
    region.SetSize(a, static_cast<itk::SizeValueType>(g.size[a]));
    spacing[a] = g.spacing_mm[a];
    origin[a] = g.origin_lps_mm[a];
    for (unsigned b = 0; b < 3; ++b) direction[a][b] = g.direction[a][b];
  }
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirection(direction);
  // Borrow the buffer; ITK must not free it.
  image->GetPixelContainer()->SetImportPointer(const_cast<T*>(volume.voxels.data()), volume.voxels.size(), false);
  itk::MetaDataDictionary& dictionary = image->GetMetaDataDictionary();
  for (const auto& [key, value] : metadata) itk::EncapsulateMetaData<std::string>(dictionary, key, value);

  AtomicOutput output(path);
  auto writer = itk::ImageFileWriter<ImageType>::New();
  writer->SetInput(image);
  writer->SetImageIO(makeImageIO(*format));
  writer->SetFileName(output.tempPath().string());
  writer->SetUseCompression(true);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    return internalError(path.string() + ": cannot write: " + describe(e));
  }
  return output.commit();
}

}  // namespace

Expected<ImageFormat> imageFormatOf(const std::filesystem::path& path, bool for_writing) {
  const std::string name = toLower(path.filename().string());
  if (endsWith(name, ".nrrd") || (!for_writing && endsWith(name, ".nhdr"))) return ImageFormat::Nrrd;
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) return ImageFormat::Nifti;
  if (endsWith(name, ".mha") || (!for_writing && endsWith(name, ".mhd"))) return ImageFormat::MetaImage;
  return badInput(path.string() + (for_writing ? ": unsupported output format (use .nrrd, .nii, .nii.gz or .mha)"
                                               : ": unsupported format (expected a DICOM folder or a "
                                                 ".nii, .nii.gz, .nrrd, .nhdr, .mha or .mhd file)"));
}

const char* formatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::Nrrd:
      return "NRRD";
    case ImageFormat::Nifti:
      return "NIfTI";
    case ImageFormat::MetaImage:
      return "MetaImage";
  }
  return "?";
}

Expected<ImageFileContents> readImageFile(const std::filesystem::path& path, int64_t max_voxels,
                                          std::vector<int16_t>& voxels) {
  return readImage(path, max_voxels, voxels);
}
Expected<ImageFileContents> readImageFile(const std::filesystem::path& path, int64_t max_voxels,
                                          std::vector<uint8_t>& voxels) {
  return readImage(path, max_voxels, voxels);
}
Status writeImageFile(const Volume<int16_t>& volume, const MetaData& metadata, const std::filesystem::path& path) {
  return writeImage(volume, metadata, path);
}
Status writeImageFile(const Volume<uint8_t>& volume, const MetaData& metadata, const std::filesystem::path& path) {
  return writeImage(volume, metadata, path);
}

}  // namespace osteon::io
