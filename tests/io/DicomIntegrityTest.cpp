#include <gtest/gtest.h>

#include "detail/DicomIntegrity.h"
#include "support/SyntheticDicom.h"
#include "support/TempDir.h"

namespace osteon::io {
namespace {

TEST(DicomIntegrity, WellFormedFilesPassInEveryTransferSyntaxWeWrite) {
  test::TempDir dir;
  test::DicomSliceSpec spec;
  test::writeDicomSlice(dir / "plain.dcm", spec);
  spec.jpeg2000_lossless = true;
  test::writeDicomSlice(dir / "j2k.dcm", spec);
  for (const char* f : {"plain.dcm", "j2k.dcm"}) {
    auto r = probeDicomFile(dir / f);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(*r, DicomProbe::WellFormed) << f;
  }
}

TEST(DicomIntegrity, FilesWithoutTheMarkerAreNotDicom) {
  test::TempDir dir;
  test::writeBytes(dir / "a.txt", "hello");
  test::writeBytes(dir / "b.bin", std::string(500, 'x'));
  EXPECT_EQ(*probeDicomFile(dir / "a.txt"), DicomProbe::NotDicom);
  EXPECT_EQ(*probeDicomFile(dir / "b.bin"), DicomProbe::NotDicom);
}

// Regression: GDCM aborts (an assertion) on some truncated files; every cut of a
// valid file must be caught here first, as an error naming the file. That includes
// a cut exactly between two elements before the pixels: such a file still parses,
// but it is an image without its pixels, not a file to leave out (its SOP Instance
// UID's random length once put the CLI test's cut there).
TEST(DicomIntegrity, EveryTruncationIsAnErrorNamingTheFile) {
  test::TempDir dir;
  for (bool compressed : {false, true}) {
    test::DicomSliceSpec spec;
    spec.jpeg2000_lossless = compressed;
    test::writeDicomSlice(dir / "whole.dcm", spec);
    const std::string bytes = test::readBytes(dir / "whole.dcm");
    for (size_t n = 132; n < bytes.size(); ++n) {
      test::writeBytes(dir / "cut.dcm", bytes.substr(0, n));
      auto r = probeDicomFile(dir / "cut.dcm");
      ASSERT_FALSE(r) << (compressed ? "JPEG 2000" : "plain") << " file cut at " << n << " of " << bytes.size()
                      << " passed as " << static_cast<int>(*r);
      EXPECT_NE(r.error().message.find("cut.dcm"), std::string::npos);
    }
  }
}

TEST(DicomIntegrity, ADicomFileThatIsNoImageIsToldApartFromACutImage) {
  test::TempDir dir;
  test::writeDicomReport(dir / "report.dcm");
  auto report = probeDicomFile(dir / "report.dcm");
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_EQ(*report, DicomProbe::NoImage);

  // The same slice cut just before its pixel data element: it parses, but is an image.
  test::writeDicomSlice(dir / "whole.dcm", test::DicomSliceSpec{});
  const std::string bytes = test::readBytes(dir / "whole.dcm");
  const size_t pixels = bytes.rfind(std::string("\xe0\x7f\x10\x00", 4));
  ASSERT_NE(pixels, std::string::npos);
  test::writeBytes(dir / "cut.dcm", bytes.substr(0, pixels));
  auto cut = probeDicomFile(dir / "cut.dcm");
  ASSERT_FALSE(cut);
  EXPECT_NE(cut.error().message.find("cut.dcm: truncated DICOM file: an image"), std::string::npos)
      << cut.error().message;
}

}  // namespace
}  // namespace osteon::io
