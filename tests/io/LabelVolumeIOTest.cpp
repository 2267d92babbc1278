#include <gtest/gtest.h>

#include "io/LabelVolumeIO.h"
#include "support/TempDir.h"

namespace osteon::io {
namespace {

using test::TempDir;

LabelledVolume twoBones() {
  VolumeGeometry g;
  g.size = {6, 5, 4};
  g.spacing_mm = {0.5, 0.5, 1.5};
  g.origin_lps_mm = {1, 2, 3};
  LabelledVolume l;
  l.image = LabelImage(g);
  for (int64_t k = 1; k < 3; ++k) {
    l.image.at(1, 1, k) = 1;
    l.image.at(2, 1, k) = 1;
    l.image.at(4, 3, k) = 7;
  }
  l.table.labels = {{1, "femur", {0.9, 0.8, 0.5}}, {7, "left tibia", {0.25, 0.5, 0.75}}};
  return l;
}

void expectSameLabels(const LabelledVolume& a, const LabelledVolume& b) {
  EXPECT_EQ(a.image.voxels, b.image.voxels);
  EXPECT_EQ(a.image.geometry.size, b.image.geometry.size);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.image.geometry.origin_lps_mm[i], b.image.geometry.origin_lps_mm[i], 1e-6);
  ASSERT_EQ(a.table.labels.size(), b.table.labels.size());
  for (size_t i = 0; i < a.table.labels.size(); ++i) {
    EXPECT_EQ(a.table.labels[i].value, b.table.labels[i].value);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.table.labels[i].color[c], b.table.labels[i].color[c], 0.003);
  }
}

TEST(SegNrrd, RoundTripKeepsNamesColoursAndValues) {
  TempDir dir;
  const LabelledVolume original = twoBones();
  ASSERT_TRUE(writeLabelVolume(original, dir / "bones.seg.nrrd"));
  auto r = readLabelVolume(dir / "bones.seg.nrrd");
  ASSERT_TRUE(r) << r.error().message;
  expectSameLabels(*r, original);
  EXPECT_EQ(r->table.labels[0].name, "femur");
  EXPECT_EQ(r->table.labels[1].name, "left tibia");
}

TEST(SegNrrd, OsteonTagsTravelAsSegmentTagsAndReadBack) {
  TempDir dir;
  LabelledVolume original = twoBones();
  original.table.tags[7] = {{"Osteon.Thresholds", "116..3071 HU (from the scan)"}, {"Osteon.Flags", "reaches-border"}};
  ASSERT_TRUE(writeLabelVolume(original, dir / "bones.seg.nrrd"));
  const std::string bytes = test::readBytes(dir / "bones.seg.nrrd");
  EXPECT_NE(bytes.find("Segment1_Tags:=Segmentation.Status:inprogress|Osteon.Thresholds:116..3071 HU (from the "
                       "scan)|Osteon.Flags:reaches-border|"),
            std::string::npos);
  auto r = readLabelVolume(dir / "bones.seg.nrrd");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->table.tags.count(1), 0u);
  ASSERT_EQ(r->table.tags.count(7), 1u);
  EXPECT_EQ(r->table.tags.at(7), original.table.tags.at(7));
}

TEST(SegNrrd, HeaderHasTheKeysThreeDSlicerReads) {
  TempDir dir;
  ASSERT_TRUE(writeLabelVolume(twoBones(), dir / "bones.seg.nrrd"));
  const std::string bytes = test::readBytes(dir / "bones.seg.nrrd");
  const std::string header = bytes.substr(0, bytes.find("\n\n"));
  for (const char* line : {"Segment0_ID:=femur", "Segment0_Name:=femur", "Segment0_LabelValue:=1", "Segment0_Layer:=0",
                           "Segment0_Color:=0.9 0.8 0.5", "Segment0_Extent:=1 2 1 1 1 2", "Segment1_Name:=left tibia",
                           "Segment1_LabelValue:=7", "Segment1_Extent:=4 4 3 3 1 2",
                           "Segmentation_MasterRepresentation:=Binary labelmap", "space: left-posterior-superior"})
    EXPECT_NE(header.find(line), std::string::npos) << line << "\n" << header;
}

TEST(SegNrrd, PlainLabelmapGetsGenericNames) {
  TempDir dir;
  LabelledVolume l = twoBones();
  l.table.labels.clear();
  ASSERT_TRUE(writeLabelVolume(l, dir / "plain.nrrd"));
  auto r = readLabelVolume(dir / "plain.nrrd");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->table.labels.size(), 2u);
  EXPECT_EQ(r->table.labels[1].name, "label-7");
}

TEST(SegNrrd, SecondLayerIsRefusedWithAClearMessage) {
  TempDir dir;
  const std::string header =
      "NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 2 2 2\nspacings: 1 1 1\nencoding: raw\n"
      "Segment0_Name:=a\nSegment0_LabelValue:=1\nSegment0_Layer:=1\n\n";
  test::writeBytes(dir / "layers.seg.nrrd", header + std::string(8, '\x01'));
  auto r = readLabelVolume(dir / "layers.seg.nrrd");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("single-layer"), std::string::npos) << r.error().message;
}

TEST(SegNrrd, ValuesAbove255AreNotALabelVolume) {
  TempDir dir;
  std::string data(4, '\0');
  data[1] = '\x01';  // 256 as little-endian uint16
  test::writeBytes(dir / "wide.nrrd",
                   "NRRD0004\ntype: unsigned short\ndimension: 3\nsizes: 2 1 1\nspacings: 1 1 1\n"
                   "encoding: raw\nendian: little\n\n" +
                       data);
  auto r = readLabelVolume(dir / "wide.nrrd");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("0–255"), std::string::npos);
}

TEST(NiftiLabels, ColourTableBesideItKeepsNamesAndColours) {
  TempDir dir;
  const LabelledVolume original = twoBones();
  ASSERT_TRUE(writeLabelVolume(original, dir / "bones.nii.gz"));
  EXPECT_EQ(test::listFolder(dir.path()), (std::vector<std::string>{"bones.ctbl", "bones.nii.gz"}));
  const std::string table = test::readBytes(dir / "bones.ctbl");
  EXPECT_NE(table.find("7 left_tibia 64 128 191 255"), std::string::npos) << table;
  auto r = readLabelVolume(dir / "bones.nii.gz");
  ASSERT_TRUE(r) << r.error().message;
  expectSameLabels(*r, original);
  EXPECT_EQ(r->table.labels[1].name, "left_tibia");
}

TEST(NiftiLabels, MalformedColourTableIsAnErrorNamingItsLine) {
  TempDir dir;
  ASSERT_TRUE(writeLabelVolume(twoBones(), dir / "bones.nii.gz"));
  test::writeBytes(dir / "bones.ctbl", "# header\n1 femur 300 0 0 255\n");
  auto r = readLabelVolume(dir / "bones.nii.gz");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("bones.ctbl:2"), std::string::npos) << r.error().message;
}

TEST(LabelVolumeErrors, MissingFileAndWrongOutputFormat) {
  TempDir dir;
  auto r = readLabelVolume(dir / "none.seg.nrrd");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("none.seg.nrrd"), std::string::npos);
  EXPECT_FALSE(writeLabelVolume(twoBones(), dir / "x.mha"));
}

}  // namespace
}  // namespace osteon::io
