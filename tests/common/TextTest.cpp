#include <gtest/gtest.h>

#include "common/Text.h"

namespace osteon {
namespace {

TEST(Text, CompoundExtensionKeepsEveryDotPart) {
  EXPECT_EQ(compoundExtension("out/knee.seg.nrrd"), ".seg.nrrd");
  EXPECT_EQ(compoundExtension("CT.NII.GZ"), ".nii.gz");
  EXPECT_EQ(compoundExtension("folder.d/noext"), "");
  EXPECT_EQ(compoundExtension(".hidden"), "");
}

TEST(Text, ParseNumbersRejectsAnythingButNumbers) {
  EXPECT_EQ(parseNumbers("1.5\\-2\\3e1", '\\'), (std::vector<double>{1.5, -2, 30}));
  EXPECT_EQ(parseNumbers(" 4 , 5 ", ','), (std::vector<double>{4, 5}));
  EXPECT_FALSE(parseNumbers("1,,2", ','));
  EXPECT_FALSE(parseNumbers("1,x", ','));
  EXPECT_FALSE(parseNumbers("", ','));
}

TEST(Text, TrimSplitAndCase) {
  EXPECT_EQ(trim("  a b \n"), "a b");
  EXPECT_EQ(split("a,b,,c", ','), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(toLower("CT.Dcm"), "ct.dcm");
  EXPECT_EQ(toUpper("ras"), "RAS");
  EXPECT_TRUE(endsWith("knee.seg.nrrd", ".nrrd"));
  EXPECT_FALSE(endsWith("nrrd", ".nrrd"));
}

TEST(Text, JoinPutsTheSeparatorBetweenParts) {
  EXPECT_EQ(join({"a", "", "b"}, ", "), "a, , b");
  EXPECT_EQ(join({"only"}, ","), "only");
  EXPECT_EQ(join({}, ","), "");
}

}  // namespace
}  // namespace osteon
