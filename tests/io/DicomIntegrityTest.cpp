#include <gtest/gtest.h>

#include "io/DicomIntegrity.h"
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
// valid file must be caught here first: as an error naming the file, or, when the
// cut falls exactly between two elements before the pixels, as a file without an
// image (which the series reader leaves out).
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
      if (r) {
        EXPECT_EQ(*r, DicomProbe::NoImage) << (compressed ? "JPEG 2000" : "plain") << " file cut at " << n;
        continue;
      }
      EXPECT_NE(r.error().message.find("cut.dcm"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace osteon::io
