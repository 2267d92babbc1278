#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "io/VolumeIO.h"
#include "support/TempDir.h"

namespace osteon::io {
namespace {

using test::TempDir;

CtVolume obliqueCt() {
  VolumeGeometry g;
  g.size = {5, 4, 3};
  g.spacing_mm = {0.8, 0.6, 2.5};
  g.origin_lps_mm = {-12.5, 30.25, -7};
  const double c = std::cos(0.4), s = std::sin(0.4);
  g.direction = {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};  // 0.4 rad about y
  CtVolume v(g);
  for (size_t i = 0; i < v.voxels.size(); ++i) v.voxels[i] = static_cast<int16_t>(-1024 + 37 * static_cast<int>(i));
  return v;
}

void expectSameGeometry(const VolumeGeometry& a, const VolumeGeometry& b) {
  EXPECT_EQ(a.size, b.size);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.spacing_mm[i], b.spacing_mm[i], 1e-5);
    EXPECT_NEAR(a.origin_lps_mm[i], b.origin_lps_mm[i], 1e-4);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.direction[i][j], b.direction[i][j], 1e-5);
  }
}

std::string rawNrrd(const std::string& header_lines, const std::string& data) {
  return "NRRD0004\n" + header_lines + "encoding: raw\nendian: little\n\n" + data;
}

std::string shorts(size_t n) { return std::string(2 * n, '\x01'); }

class RoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RoundTrip, KeepsValuesSpacingOriginAndDirection) {
  TempDir dir;
  const CtVolume original = obliqueCt();
  const auto path = dir / (std::string("ct") + GetParam());
  ASSERT_TRUE(writeCtVolume(original, path));
  auto r = readCtVolume(path);
  ASSERT_TRUE(r) << r.error().message;
  expectSameGeometry(r->volume.geometry, original.geometry);
  EXPECT_EQ(r->volume.voxels, original.voxels);
  EXPECT_EQ(test::listFolder(dir.path()).size(), 1u) << "no temporary file left behind";
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip, ::testing::Values(".nrrd", ".nii.gz", ".nii", ".mha"));

TEST(ImageFiles, DetachedNrrdHeaderIsRead) {
  TempDir dir;
  std::string data(2 * 24, '\0');
  for (int i = 0; i < 24; ++i) {
    const int16_t v = static_cast<int16_t>(i * 10 - 50);
    std::memcpy(&data[2 * i], &v, 2);
  }
  test::writeBytes(dir / "ct.raw", data);
  test::writeBytes(dir / "ct.nhdr",
                   "NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 3 2\n"
                   "space directions: (0.5,0,0) (0,0.5,0) (0,0,3)\nspace origin: (1,2,3)\nencoding: raw\n"
                   "endian: little\ndata file: ct.raw\n");
  auto r = readCtVolume(dir / "ct.nhdr");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->volume.geometry.size, (Index3{4, 3, 2}));
  EXPECT_NEAR(r->volume.geometry.spacing_mm[2], 3.0, 1e-9);
  EXPECT_NEAR(r->volume.geometry.origin_lps_mm[1], 2.0, 1e-9);
  EXPECT_EQ(r->volume.at(3, 2, 1), 23 * 10 - 50);
}

TEST(ImageFiles, FloatValuesAreRoundedAndOutOfRangeOnesClampedWithAWarning) {
  TempDir dir;
  std::string data(4 * 2, '\0');
  const float values[2] = {12.6f, 1e6f};
  std::memcpy(data.data(), values, 8);
  test::writeBytes(dir / "f.nrrd", rawNrrd("type: float\ndimension: 3\nsizes: 2 1 1\nspacings: 1 1 1\n", data));
  auto r = readCtVolume(dir / "f.nrrd");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->volume.voxels[0], 13);
  EXPECT_EQ(r->volume.voxels[1], 32767);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("clamped"), std::string::npos);
}

void expectBadInput(const Expected<LoadedCt>& r, const std::string& file, const std::string& text) {
  ASSERT_FALSE(r) << "expected an error mentioning '" << text << "'";
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().message.find(file), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find(text), std::string::npos) << r.error().message;
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << r.error().message;
}

TEST(ImageFilesErrors, ReadOptionsOutsideTheirRangesAreRefusedByName) {
  TempDir dir;
  test::writeBytes(dir / "ok.nrrd", rawNrrd("type: short\ndimension: 3\nsizes: 2 2 2\nspacings: 1 1 1\n", shorts(8)));
  ASSERT_TRUE(readCtVolume(dir / "ok.nrrd"));
  ReadOptions none;
  none.max_voxels = 0;
  ReadOptions gap;
  gap.slice_gap_tolerance = -0.1;
  for (const auto& [options, key] : {std::pair{none, "io.max_voxels"}, std::pair{gap, "io.slice_gap_tolerance"}}) {
    const auto r = readCtVolume(dir / "ok.nrrd", options);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message.find(key), 0u) << r.error().message;
  }
}

TEST(ImageFilesErrors, ZeroSpacing) {
  TempDir dir;
  test::writeBytes(dir / "z.nrrd", rawNrrd("type: short\ndimension: 3\nsizes: 2 2 2\nspacings: 0 1 1\n", shorts(8)));
  expectBadInput(readCtVolume(dir / "z.nrrd"), "z.nrrd", "spacing");
}

TEST(ImageFilesErrors, NegativeSpacing) {
  TempDir dir;
  test::writeBytes(dir / "n.mha",
                   "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementSpacing = 1 -1 1\nElementType = MET_SHORT\n"
                   "ElementDataFile = LOCAL\n" +
                       shorts(8));
  expectBadInput(readCtVolume(dir / "n.mha"), "n.mha", "spacing");
}

TEST(ImageFilesErrors, TruncatedData) {
  TempDir dir;
  test::writeBytes(dir / "t.nrrd",
                   rawNrrd("type: short\ndimension: 3\nsizes: 10 10 10\nspacings: 1 1 1\n", shorts(100)));
  expectBadInput(readCtVolume(dir / "t.nrrd"), "t.nrrd", "voxel data");
}

// Writes a valid volume as `name`, drops `cut` bytes from its end, and expects the
// reader to refuse it with a message naming the file.
void expectTruncatedFileRefused(const std::string& name, size_t cut) {
  TempDir dir;
  ASSERT_TRUE(writeCtVolume(obliqueCt(), dir / name));
  const std::string bytes = test::readBytes(dir / name);
  test::writeBytes(dir / name, bytes.substr(0, bytes.size() - cut));
  auto r = readCtVolume(dir / name);
  ASSERT_FALSE(r) << name << " cut by " << cut << " bytes was accepted";
  EXPECT_EQ(r.error().kind, ErrorKind::BadInput);
  EXPECT_NE(r.error().message.find(name), std::string::npos) << r.error().message;
}

TEST(ImageFilesErrors, TruncatedGzipNifti) { expectTruncatedFileRefused("c.nii.gz", 60); }
TEST(ImageFilesErrors, TruncatedPlainNifti) { expectTruncatedFileRefused("c.nii", 20); }
TEST(ImageFilesErrors, TruncatedGzipNrrd) { expectTruncatedFileRefused("c.nrrd", 30); }
TEST(ImageFilesErrors, TruncatedCompressedMetaImage) { expectTruncatedFileRefused("c.mha", 30); }

TEST(ImageFilesErrors, TruncatedRawMetaImageAndMissingDataFile) {
  TempDir dir;
  const std::string header =
      "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementSpacing = 1 1 1\n"
      "ElementType = MET_SHORT\n";
  test::writeBytes(dir / "raw.mha", header + "ElementDataFile = LOCAL\n" + shorts(50));
  expectBadInput(readCtVolume(dir / "raw.mha"), "raw.mha", "truncated");
  test::writeBytes(dir / "ext.mhd", header + "ElementDataFile = ext.raw\n");
  expectBadInput(readCtVolume(dir / "ext.mhd"), "ext.mhd", "ext.raw");
  test::writeBytes(dir / "ext.raw", shorts(64));
  auto whole = readCtVolume(dir / "ext.mhd");
  ASSERT_TRUE(whole) << whole.error().message;
  EXPECT_EQ(whole->volume.geometry.size, (Index3{4, 4, 4}));
}

TEST(ImageFilesErrors, ANiftiHeaderClaimingMoreBytesThanAnIntegerHoldsIsNamedNotOverflowed) {
  // Found by fuzz_nifti_check: a header claiming 8e19 bytes, cast to a 64-bit
  // integer for the message (undefined behaviour). Here 32767⁵ voxels of 16 bytes.
  TempDir dir;
  std::string header(352, '\0');
  const auto put16 = [&](size_t at, int16_t v) { std::memcpy(&header[at], &v, 2); };
  const int32_t size = 348;
  std::memcpy(&header[0], &size, 4);
  put16(40, 5);
  for (size_t d = 0; d < 5; ++d) put16(42 + 2 * d, 32767);
  put16(70, 1792);  // complex128: 16 bytes a voxel
  put16(72, 128);
  const float offset = 352;
  std::memcpy(&header[108], &offset, 4);
  std::memcpy(&header[344], "n+1", 4);
  test::writeBytes(dir / "huge.nii", header);
  expectBadInput(readCtVolume(dir / "huge.nii"), "huge.nii",
                 "truncated: holds 352 bytes where its header needs 6.04e+23");
}

TEST(ImageFilesErrors, CorruptHeader) {
  TempDir dir;
  test::writeBytes(dir / "c.nrrd", "this is not a nrrd header at all\n\x01\x02");
  expectBadInput(readCtVolume(dir / "c.nrrd"), "c.nrrd", "NRRD");
}

TEST(ImageFilesErrors, HeaderClaimingTooManyVoxelsIsRefusedBeforeAllocating) {
  TempDir dir;
  test::writeBytes(dir / "huge.nrrd",
                   rawNrrd("type: short\ndimension: 3\nsizes: 100000 100000 100000\nspacings: 1 1 1\n", shorts(8)));
  expectBadInput(readCtVolume(dir / "huge.nrrd"), "huge.nrrd", "io.max_voxels");
}

TEST(ImageFilesErrors, EmptyFileAndUnsupportedFormat) {
  TempDir dir;
  test::writeBytes(dir / "e.nrrd", "");
  expectBadInput(readCtVolume(dir / "e.nrrd"), "e.nrrd", "empty");
  test::writeBytes(dir / "scan.png", "png");
  expectBadInput(readCtVolume(dir / "scan.png"), "scan.png", "unsupported format");
}

TEST(ImageFilesErrors, MultiComponentVolume) {
  TempDir dir;
  test::writeBytes(
      dir / "rgb.nrrd",
      rawNrrd("type: short\ndimension: 4\nsizes: 3 2 2 2\nkinds: vector domain domain domain\n", shorts(24)));
  auto r = readCtVolume(dir / "rgb.nrrd");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("rgb.nrrd"), std::string::npos);
}

TEST(ImageFilesErrors, UnwritableOutputLeavesNothingBehind) {
  TempDir dir;
  test::writeBytes(dir / "file", "x");
  Status s = writeCtVolume(obliqueCt(), dir / "file" / "ct.nrrd");
  ASSERT_FALSE(s);
  EXPECT_EQ(test::listFolder(dir.path()), std::vector<std::string>{"file"});
  EXPECT_FALSE(writeCtVolume(obliqueCt(), dir / "ct.png"));
}

}  // namespace
}  // namespace osteon::io
