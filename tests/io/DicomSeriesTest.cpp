#include <gtest/gtest.h>

#include <cmath>

#include "io/VolumeIO.h"
#include "support/SyntheticDicom.h"
#include "support/TempDir.h"

namespace osteon::io {
namespace {

using test::DicomSliceSpec;
using test::TempDir;

// Slice k holds stored value 100 * (k + 1) + column index.
DicomSliceSpec sliceAt(double z, int k) {
  DicomSliceSpec s;
  s.position = {-5, -3, z};
  s.stored.resize(static_cast<size_t>(s.rows * s.columns));
  for (int r = 0; r < s.rows; ++r)
    for (int c = 0; c < s.columns; ++c)
      s.stored[static_cast<size_t>(r * s.columns + c)] = static_cast<int16_t>(100 * (k + 1) + c);
  return s;
}

// Writes `count` axial slices 2 mm apart, named so that file-name order is the
// reverse of position order.
void writeAxialSeries(const std::filesystem::path& dir, int count,
                      const std::string& uid = DicomSliceSpec{}.series_uid) {
  for (int k = 0; k < count; ++k) {
    DicomSliceSpec s = sliceAt(10.0 + 2.0 * k, k);
    s.series_uid = uid;
    test::writeDicomSlice(dir / ("slice-" + std::to_string(count - k) + ".dcm"), s);
  }
}

void expectBadInputMentioning(const Expected<LoadedCt>& r, const std::string& text) {
  ASSERT_FALSE(r) << "expected an error mentioning '" << text << "'";
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().message.find(text), std::string::npos) << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "errors are one line";
}

TEST(DicomSeries, SlicesAreOrderedByPositionNotFileName) {
  TempDir dir;
  writeAxialSeries(dir.path(), 4);
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  const CtVolume& v = r->volume;
  EXPECT_EQ(v.geometry.size, (Index3{8, 6, 4}));
  EXPECT_NEAR(v.geometry.spacing_mm[0], 0.75, 1e-9);  // column spacing
  EXPECT_NEAR(v.geometry.spacing_mm[1], 0.5, 1e-9);   // row spacing
  EXPECT_NEAR(v.geometry.spacing_mm[2], 2.0, 1e-9);
  EXPECT_NEAR(v.geometry.origin_lps_mm[2], 10.0, 1e-9);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(v.at(3, 2, k), 100 * (k + 1) + 3 - 1024) << "slice " << k;
  EXPECT_EQ(r->format, "DICOM");
  EXPECT_EQ(r->modality, "CT");
  EXPECT_TRUE(r->warnings.empty());
}

TEST(DicomSeries, ObliqueSlicesAreSortedAlongTheirNormal) {
  // Coronal slices: rows along x, columns along z; the normal row × column is −y,
  // so the first slice of the volume is the one with the largest y.
  TempDir dir;
  for (int k = 0; k < 3; ++k) {
    DicomSliceSpec s = sliceAt(0, k);
    s.orientation = {1, 0, 0, 0, 0, 1};
    s.position = {0, 3.0 * k, 0};
    test::writeDicomSlice(dir / ("c" + std::to_string(k) + ".dcm"), s);
  }
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  const VolumeGeometry& g = r->volume.geometry;
  EXPECT_NEAR(g.spacing_mm[2], 3.0, 1e-9);
  EXPECT_NEAR(g.origin_lps_mm[1], 6.0, 1e-9);
  EXPECT_NEAR(g.direction[1][2], -1.0, 1e-9);  // third axis = normal = −y
  EXPECT_NEAR(g.direction[2][1], 1.0, 1e-9);   // columns run along z
  EXPECT_EQ(r->volume.at(0, 0, 0), 300 - 1024) << "the slice at y = 6 comes first";
  EXPECT_EQ(r->volume.at(0, 0, 2), 100 - 1024);
  // A voxel's LPS position matches its slice's ImagePositionPatient.
  const Vec3 p = g.indexToLps({0, 0, 1});
  EXPECT_NEAR(p[1], 3.0, 1e-9);
}

TEST(DicomSeries, RescaleSlopeAndInterceptGiveHounsfieldUnits) {
  TempDir dir;
  for (int k = 0; k < 2; ++k) {
    DicomSliceSpec s = sliceAt(k * 1.0, k);
    s.slope = 2.0;
    s.intercept = -1000.0;
    test::writeDicomSlice(dir / ("s" + std::to_string(k) + ".dcm"), s);
  }
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->volume.at(5, 1, 1), 2 * (200 + 5) - 1000);
}

TEST(DicomSeries, Jpeg2000LosslessSlicesDecodeExactly) {
  TempDir dir;
  for (int k = 0; k < 3; ++k) {
    DicomSliceSpec s = sliceAt(k * 1.5, k);
    s.jpeg2000_lossless = true;
    test::writeDicomSlice(dir / ("j" + std::to_string(k) + ".dcm"), s);
  }
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 8; ++c) EXPECT_EQ(r->volume.at(c, 4, k), 100 * (k + 1) + c - 1024);
}

TEST(DicomSeries, SeveralSeriesDefaultToTheLargestAndCanBeChosen) {
  TempDir dir;
  writeAxialSeries(dir.path(), 5, "1.2.3.5");
  for (int k = 0; k < 2; ++k) {
    DicomSliceSpec s = sliceAt(k, k);
    s.series_uid = "1.2.3.2";
    test::writeDicomSlice(dir / ("other-" + std::to_string(k) + ".dcm"), s);
  }
  auto series = listDicomSeries(dir.path());
  ASSERT_TRUE(series);
  ASSERT_EQ(series->size(), 2u);
  EXPECT_EQ((*series)[0].uid, "1.2.3.5");
  EXPECT_EQ((*series)[0].slice_count, 5);
  EXPECT_EQ((*series)[1].slice_count, 2);

  auto largest = readCtVolume(dir.path());
  ASSERT_TRUE(largest) << largest.error().message;
  EXPECT_EQ(largest->volume.geometry.size[2], 5);
  ASSERT_EQ(largest->warnings.size(), 1u);
  EXPECT_NE(largest->warnings[0].find("--series"), std::string::npos);

  ReadOptions pick;
  pick.series_uid = "1.2.3.2";
  auto chosen = readCtVolume(dir.path(), pick);
  ASSERT_TRUE(chosen) << chosen.error().message;
  EXPECT_EQ(chosen->volume.geometry.size[2], 2);

  pick.series_uid = "9.9.9";
  expectBadInputMentioning(readCtVolume(dir.path(), pick), "1.2.3.5 (5 slices)");
}

TEST(DicomSeries, NonDicomFilesBesideTheSeriesAreLeftOutWithAWarning) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  test::writeBytes(dir / "LICENSE.txt", "CC BY 4.0\n");
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->volume.geometry.size[2], 3);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("left out 1"), std::string::npos);
}

TEST(DicomSeries, NonCtModalityIsAWarningNotAnError) {
  TempDir dir;
  for (int k = 0; k < 2; ++k) {
    DicomSliceSpec s = sliceAt(k, k);
    s.modality = "MR";
    test::writeDicomSlice(dir / ("m" + std::to_string(k) + ".dcm"), s);
  }
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("modality is 'MR'"), std::string::npos);
}

// Anonymised series: no UIDs to group by, and often no file extension either.
TEST(DicomSeries, SeriesWithRemovedUidsAndNoExtensionIsGroupedByGeometry) {
  TempDir dir;
  for (int k = 0; k < 5; ++k) {
    const std::filesystem::path file = dir.path() / ("IM" + std::to_string(k));
    test::writeDicomSlice(file, sliceAt(10.0 + 2.0 * (4 - k), 4 - k));
    test::anonymiseDicomUids(file, test::UidTreatment::Removed);
  }
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->volume.geometry.size, (Index3{8, 6, 5}));
  for (int k = 0; k < 5; ++k) EXPECT_EQ(r->volume.at(3, 2, k), 100 * (k + 1) + 3 - 1024) << "slice " << k;
  EXPECT_TRUE(r->warnings.empty());
  EXPECT_EQ(r->series_uid, "geometry-1");
  EXPECT_EQ(r->series_grouping.rfind("geometry, no SeriesInstanceUID (frame of reference none, orientation", 0), 0)
      << r->series_grouping;
}

TEST(DicomSeries, BlankUidsAreGroupedByGeometryToo) {
  TempDir dir;
  writeAxialSeries(dir.path(), 4);
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    test::anonymiseDicomUids(entry.path(), test::UidTreatment::Blank);
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->volume.geometry.size[2], 4);
  EXPECT_EQ(r->series_uid, "geometry-1");
}

TEST(DicomSeries, AnonymisedSeriesOfDifferentGeometryStayApart) {
  // Five axial slices and three coronal ones, all without UIDs: two series, the
  // larger read, the other named in a warning and readable with --series.
  TempDir dir;
  for (int k = 0; k < 5; ++k) {
    const std::filesystem::path file = dir.path() / ("a" + std::to_string(k));
    test::writeDicomSlice(file, sliceAt(10.0 + 2.0 * k, k));
    test::anonymiseDicomUids(file, test::UidTreatment::Removed);
  }
  for (int k = 0; k < 3; ++k) {
    DicomSliceSpec s = sliceAt(0, k);
    s.orientation = {1, 0, 0, 0, 0, -1};
    s.position = {-5, 2.0 * k, 20};
    const std::filesystem::path file = dir.path() / ("c" + std::to_string(k));
    test::writeDicomSlice(file, s);
    test::anonymiseDicomUids(file, test::UidTreatment::Removed);
  }
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->volume.geometry.size[2], 5);
  ASSERT_EQ(r->series.size(), 2u);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("holds 2 series"), std::string::npos) << r->warnings[0];
  ReadOptions other;
  other.series_uid = r->series[1].uid;
  auto coronal = readCtVolume(dir.path(), other);
  ASSERT_TRUE(coronal) << coronal.error().message;
  EXPECT_EQ(coronal->volume.geometry.size[2], 3);
}

TEST(DicomSeries, FilesWithAUidKeepItsGrouping) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  auto r = readCtVolume(dir.path());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->series_uid, DicomSliceSpec{}.series_uid);
  EXPECT_EQ(r->series_grouping, "SeriesInstanceUID");
}

TEST(DicomSeriesErrors, GantryTiltIsRefusedByName) {
  // Each slice steps 0.5 mm posterior per 2 mm along its normal: a 14 degree tilt.
  TempDir dir;
  for (int k = 0; k < 4; ++k) {
    DicomSliceSpec s = sliceAt(10.0 + 2.0 * k, k);
    s.position[1] += 0.5 * k;
    test::writeDicomSlice(dir.path() / ("s" + std::to_string(k) + ".dcm"), s);
  }
  expectBadInputMentioning(readCtVolume(dir.path()), "gantry tilt");
  expectBadInputMentioning(readCtVolume(dir.path()), "(14 degrees)");
}

TEST(DicomSeriesErrors, MissingPath) {
  TempDir dir;
  expectBadInputMentioning(readCtVolume(dir / "nowhere"), "nowhere: no such file or folder");
}

TEST(DicomSeriesErrors, EmptyFolder) {
  TempDir dir;
  expectBadInputMentioning(readCtVolume(dir.path()), "folder is empty");
}

TEST(DicomSeriesErrors, FolderWithoutDicom) {
  TempDir dir;
  test::writeBytes(dir / "notes.txt", "not an image");
  test::writeBytes(dir / "data.bin", std::string(1000, '\x7f'));
  expectBadInputMentioning(readCtVolume(dir.path()), "no DICOM image files");
}

TEST(DicomSeriesErrors, CorruptDicomFileIsNamed) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  std::string junk(2000, '\0');
  for (size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>((i * 7919) % 251);
  test::writeBytes(dir / "broken.dcm", junk);
  expectBadInputMentioning(readCtVolume(dir.path()), "broken.dcm");
}

TEST(DicomSeriesErrors, TruncatedPixelDataIsNamed) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  test::truncateFile(dir / "slice-2.dcm", 0.9);  // cuts into the pixel data at the end
  expectBadInputMentioning(readCtVolume(dir.path()), "slice-2.dcm");
}

TEST(DicomSeriesErrors, TruncatedHeaderIsNamed) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  test::truncateFile(dir / "slice-3.dcm", 0.2);
  expectBadInputMentioning(readCtVolume(dir.path()), "slice-3.dcm");
}

TEST(DicomSeriesErrors, SlicesOfMixedSize) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  DicomSliceSpec s = sliceAt(20, 0);
  s.rows = 4;
  test::writeDicomSlice(dir / "small.dcm", s);
  expectBadInputMentioning(readCtVolume(dir.path()), "mixed size");
}

TEST(DicomSeriesErrors, SlicesOfMixedPixelSpacing) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  DicomSliceSpec s = sliceAt(16, 3);
  s.row_spacing = 0.9;
  test::writeDicomSlice(dir / "wide.dcm", s);
  expectBadInputMentioning(readCtVolume(dir.path()), "mixed pixel spacing");
}

TEST(DicomSeriesErrors, DuplicateSlicePositions) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  test::writeDicomSlice(dir / "again.dcm", sliceAt(12.0, 1));
  expectBadInputMentioning(readCtVolume(dir.path()), "duplicate slice position");
}

TEST(DicomSeriesErrors, UnevenSliceGapsSuggestMissingSlices) {
  TempDir dir;
  for (double z : {0.0, 2.0, 4.0, 8.0, 10.0})
    test::writeDicomSlice(dir / ("z" + std::to_string(int(z)) + ".dcm"), sliceAt(z, 0));
  expectBadInputMentioning(readCtVolume(dir.path()), "missing slices?");
}

TEST(DicomSeriesErrors, ZeroPixelSpacing) {
  TempDir dir;
  writeAxialSeries(dir.path(), 2);
  test::overrideDicomTag(dir / "slice-1.dcm", 0x0028, 0x0030, "0\\0");
  expectBadInputMentioning(readCtVolume(dir.path()), "must be positive");
}

TEST(DicomSeriesErrors, NegativePixelSpacing) {
  TempDir dir;
  writeAxialSeries(dir.path(), 2);
  test::overrideDicomTag(dir / "slice-2.dcm", 0x0028, 0x0030, "-0.5\\0.75");
  expectBadInputMentioning(readCtVolume(dir.path()), "must be positive");
}

TEST(DicomSeriesErrors, MoreVoxelsThanTheLimitIsRefusedBeforeReading) {
  TempDir dir;
  writeAxialSeries(dir.path(), 3);
  ReadOptions options;
  options.max_voxels = 100;  // the series has 8 × 6 × 3 = 144
  expectBadInputMentioning(readCtVolume(dir.path(), options), "io.max_voxels");
}

TEST(DicomSeriesErrors, MissingImagePosition) {
  TempDir dir;
  writeAxialSeries(dir.path(), 2);
  test::overrideDicomTag(dir / "slice-1.dcm", 0x0020, 0x0032, "1\\2");
  expectBadInputMentioning(readCtVolume(dir.path()), "ImagePositionPatient");
}

}  // namespace
}  // namespace osteon::io
