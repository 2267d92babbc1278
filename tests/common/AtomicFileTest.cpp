#include <gtest/gtest.h>

#include <fstream>

#include "common/AtomicFile.h"
#include "common/TextFile.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

TEST(AtomicOutput, TempPathKeepsTheCompoundExtensionBesideTheTarget) {
  test::TempDir dir;
  AtomicOutput out(dir / "knee.seg.nrrd");
  EXPECT_EQ(out.tempPath().parent_path(), dir.path());
  EXPECT_TRUE(out.tempPath().string().size() > 9);
  EXPECT_EQ(out.tempPath().string().substr(out.tempPath().string().size() - 9), ".seg.nrrd");
  EXPECT_NE(out.tempPath(), out.target());
}

TEST(AtomicOutput, NothingAppearsUnlessCommitted) {
  test::TempDir dir;
  {
    AtomicOutput out(dir / "a.txt");
    std::ofstream(out.tempPath()) << "half";
  }  // abandoned: e.g. the writer failed
  EXPECT_TRUE(test::listFolder(dir.path()).empty());

  {
    AtomicOutput out(dir / "a.txt");
    std::ofstream(out.tempPath()) << "whole";
    ASSERT_TRUE(out.commit());
  }
  EXPECT_EQ(test::listFolder(dir.path()), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(test::readBytes(dir / "a.txt"), "whole");
}

TEST(AtomicOutput, CommitWithoutAFileIsAnError) {
  test::TempDir dir;
  AtomicOutput out(dir / "b.txt");
  EXPECT_FALSE(out.commit());
}

TEST(TextFile, WritesAtomicallyAndReadsBack) {
  test::TempDir dir;
  ASSERT_TRUE(writeTextFile("hello\n", dir / "sub" / "t.txt"));
  auto text = readTextFile(dir / "sub" / "t.txt");
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, "hello\n");
  EXPECT_EQ(test::listFolder(dir / "sub"), std::vector<std::string>{"t.txt"});
}

TEST(TextFile, MissingFileAndFolderAreBadInputNamingThePath) {
  test::TempDir dir;
  auto missing = readTextFile(dir / "nope.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, ErrorKind::BadInput);
  EXPECT_NE(missing.error().message.find("nope.json"), std::string::npos);
  EXPECT_FALSE(readTextFile(dir.path()));
}

TEST(PrepareOutputFolder, RefusesAFileWhereTheFolderShouldBe) {
  test::TempDir dir;
  test::writeBytes(dir / "plain", "x");
  Status s = prepareOutputFolder(dir / "plain" / "out.nrrd");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("not a folder"), std::string::npos);
}

}  // namespace
}  // namespace osteon
