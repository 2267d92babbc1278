#include "support/SyntheticDicom.h"

#include <stdexcept>

#include <gdcmAttribute.h>
#include <gdcmImage.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageWriter.h>
#include <gdcmReader.h>
#include <gdcmUIDGenerator.h>
#include <gdcmWriter.h>

namespace osteon::test {

void writeDicomSlice(const std::filesystem::path& path, const DicomSliceSpec& spec) {
  gdcm::SmartPointer<gdcm::Image> image = new gdcm::Image;
  image->SetNumberOfDimensions(2);
  image->SetDimension(0, static_cast<unsigned>(spec.columns));
  image->SetDimension(1, static_cast<unsigned>(spec.rows));
  image->SetPixelFormat(gdcm::PixelFormat::INT16);
  image->SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
  image->SetSpacing(0, spec.column_spacing);
  image->SetSpacing(1, spec.row_spacing);
  image->SetSpacing(2, 1.0);
  for (unsigned a = 0; a < 3; ++a) image->SetOrigin(a, spec.position[a]);
  image->SetDirectionCosines(spec.orientation.data());
  image->SetSlope(spec.slope);
  image->SetIntercept(spec.intercept);

  std::vector<int16_t> stored = spec.stored;
  stored.resize(static_cast<size_t>(spec.rows * spec.columns), 0);
  gdcm::DataElement pixels(gdcm::Tag(0x7fe0, 0x0010));
  pixels.SetByteValue(reinterpret_cast<const char*>(stored.data()), static_cast<uint32_t>(stored.size() * 2));
  image->SetDataElement(pixels);
  image->SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);

  gdcm::ImageWriter writer;
  if (spec.jpeg2000_lossless) {
    gdcm::ImageChangeTransferSyntax change;
    change.SetTransferSyntax(gdcm::TransferSyntax::JPEG2000Lossless);
    change.SetInput(*image);
    if (!change.Change()) throw std::runtime_error("GDCM cannot encode JPEG 2000");
    writer.SetImage(change.GetOutput());
  } else {
    writer.SetImage(*image);
  }
  gdcm::DataSet& ds = writer.GetFile().GetDataSet();
  gdcm::UIDGenerator uids;
  const auto put = [&ds](uint16_t g, uint16_t e, const std::string& v, gdcm::VR vr) {
    gdcm::DataElement de(gdcm::Tag(g, e));
    de.SetVR(vr);
    std::string even = v;
    if (even.size() % 2) even += (vr == gdcm::VR::UI ? '\0' : ' ');
    de.SetByteValue(even.data(), static_cast<uint32_t>(even.size()));
    ds.Replace(de);
  };
  put(0x0008, 0x0016, "1.2.840.10008.5.1.4.1.1.2", gdcm::VR::UI);  // CT Image Storage
  put(0x0008, 0x0018, uids.Generate(), gdcm::VR::UI);
  put(0x0008, 0x0060, spec.modality, gdcm::VR::CS);
  put(0x0020, 0x000d, "1.2.826.0.1.3680043.9.7777.0", gdcm::VR::UI);
  put(0x0020, 0x000e, spec.series_uid, gdcm::VR::UI);
  put(0x0008, 0x103e, "synthetic test series", gdcm::VR::LO);
  writer.SetFileName(path.string().c_str());
  if (!writer.Write()) throw std::runtime_error("GDCM cannot write " + path.string());
}

void writeDicomReport(const std::filesystem::path& path) {
  gdcm::Writer writer;
  gdcm::DataSet& ds = writer.GetFile().GetDataSet();
  gdcm::UIDGenerator uids;
  const auto put = [&ds](uint16_t g, uint16_t e, std::string v, gdcm::VR vr) {
    gdcm::DataElement de(gdcm::Tag(g, e));
    de.SetVR(vr);
    if (v.size() % 2) v += (vr == gdcm::VR::UI ? '\0' : ' ');
    de.SetByteValue(v.data(), static_cast<uint32_t>(v.size()));
    ds.Replace(de);
  };
  put(0x0008, 0x0016, "1.2.840.10008.5.1.4.1.1.88.11", gdcm::VR::UI);  // Basic Text SR
  put(0x0008, 0x0018, uids.Generate(), gdcm::VR::UI);
  put(0x0008, 0x0060, "SR", gdcm::VR::CS);
  put(0x0020, 0x000d, "1.2.826.0.1.3680043.9.7777.0", gdcm::VR::UI);
  put(0x0020, 0x000e, "1.2.826.0.1.3680043.9.7777.99", gdcm::VR::UI);
  writer.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
  writer.GetFile().GetHeader().FillFromDataSet(ds);
  writer.SetFileName(path.string().c_str());
  if (!writer.Write()) throw std::runtime_error("GDCM cannot write " + path.string());
}

void overrideDicomTag(const std::filesystem::path& path, uint16_t group, uint16_t element, const std::string& value) {
  gdcm::Reader reader;
  reader.SetFileName(path.string().c_str());
  if (!reader.Read()) throw std::runtime_error("GDCM cannot read " + path.string());
  gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  gdcm::DataElement de = ds.GetDataElement(gdcm::Tag(group, element));
  de.SetTag(gdcm::Tag(group, element));
  std::string even = value;
  if (even.size() % 2) even += ' ';
  de.SetByteValue(even.data(), static_cast<uint32_t>(even.size()));
  ds.Replace(de);
  gdcm::Writer writer;
  writer.SetFile(reader.GetFile());
  writer.SetFileName(path.string().c_str());
  if (!writer.Write()) throw std::runtime_error("GDCM cannot rewrite " + path.string());
}

void anonymiseDicomUids(const std::filesystem::path& path, UidTreatment treatment) {
  gdcm::Reader reader;
  reader.SetFileName(path.string().c_str());
  if (!reader.Read()) throw std::runtime_error("GDCM cannot read " + path.string());
  gdcm::File& file = reader.GetFile();
  auto anonymise = [treatment](gdcm::DataSet& ds, const gdcm::Tag& tag) {
    if (treatment == UidTreatment::Removed) {
      ds.Remove(tag);
      return;
    }
    gdcm::DataElement de(tag);
    de.SetVR(gdcm::VR::UI);
    de.SetByteValue("", 0);
    ds.Replace(de);
  };
  for (const gdcm::Tag& tag :
       {gdcm::Tag(0x0020, 0x000d), gdcm::Tag(0x0020, 0x000e), gdcm::Tag(0x0008, 0x0018), gdcm::Tag(0x0020, 0x0052)})
    anonymise(file.GetDataSet(), tag);
  anonymise(file.GetHeader(), gdcm::Tag(0x0002, 0x0003));  // the meta header's copy of the SOP Instance UID
  gdcm::Writer writer;
  writer.SetFile(file);
  writer.SetFileName(path.string().c_str());
  writer.CheckFileMetaInformationOff();  // keep the meta header as the anonymiser left it
  if (!writer.Write()) throw std::runtime_error("GDCM cannot rewrite " + path.string());
}

void truncateFile(const std::filesystem::path& path, double fraction) {
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, static_cast<uintmax_t>(size * fraction));
}

}  // namespace osteon::test
