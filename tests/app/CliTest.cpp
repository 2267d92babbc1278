// The osteon executable as a user meets it: exit codes, one-line errors, files.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <fstream>

#include "CliRunner.h"
#include "formats/PlacementsFile.h"
#include "support/SyntheticDicom.h"
#include "support/TempDir.h"

namespace osteon {
namespace {

using test::CommandResult;
using test::osteon;
using test::run;

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Cli, HelpOnEverySubcommandExitsZero) {
  for (const char* args : {"--help", "phantom --help", "info --help", "convert --help", "segment --help", "mesh --help",
                           "report --help", "studio --help"}) {
    const CommandResult r = osteon(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << args;
  }
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(osteon("").exit_code, 2);
  EXPECT_EQ(osteon("frobnicate").exit_code, 2);
  EXPECT_EQ(osteon("info").exit_code, 2) << "missing input";
  EXPECT_EQ(osteon("phantom --no-such-flag").exit_code, 2);
}

TEST(Cli, AMistypedCommandIsNamedOnceWithTheCommandsThereAre) {
  for (const char* args : {"frobnicate x", "--quiet frobnicate", "--config config/osteon.yaml segmnet a.nrrd"}) {
    const CommandResult r = osteon(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(countLines(r.output), 1) << r.output;
    EXPECT_NE(r.output.find("unknown command '"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(phantom, info, convert, segment, mesh, report, view, studio, run)"), std::string::npos)
        << r.output;
  }
  // A subcommand's own help, not the main one.
  const CommandResult studio = osteon("studio --help");
  EXPECT_EQ(studio.exit_code, 0);
  EXPECT_NE(studio.output.find("Usage: osteon studio"), std::string::npos) << studio.output;
}

TEST(Cli, MissingInputIsOneLineNamingThePathAndExitsTwo) {
  const CommandResult r = osteon("info /nonexistent/scan.nrrd");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "osteon: error: /nonexistent/scan.nrrd: no such file or folder\n");
}

TEST(Cli, UnknownConfigKeyAndOutOfRangeValueNameTheKey) {
  test::TempDir dir;
  CommandResult r = osteon("--set phantom.nosie=3 phantom -o " + dir.path().string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown key 'phantom.nosie'"), std::string::npos) << r.output;
  r = osteon("phantom --noise -5 -o " + dir.path().string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("phantom.noise_sigma_hu"), std::string::npos) << r.output;
  EXPECT_EQ(countLines(r.output), 1) << r.output;
  EXPECT_TRUE(test::listFolder(dir.path()).empty()) << "nothing written on bad input";
}

TEST(Cli, BadConfigFileIsNamed) {
  test::TempDir dir;
  test::writeBytes(dir / "bad.yaml", "phantom:\n  seed: [1\n");
  const CommandResult r = osteon("--config " + (dir / "bad.yaml").string() + " phantom -o " + dir.path().string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.yaml"), std::string::npos) << r.output;
}

TEST(Cli, PhantomWritesCtTruthAndSeedsThatInfoAndConvertRead) {
  test::TempDir dir;
  const std::string out = dir.path().string();
  CommandResult r = osteon("phantom --size 64,64,24 --seed 5 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::listFolder(dir.path()),
            (std::vector<std::string>{"knee-seeds-interior.mrk.json", "knee-seeds.mrk.json", "knee-truth.seg.nrrd",
                                      "knee.nrrd"}));
  EXPECT_NE(r.output.find("femur"), std::string::npos);

  r = osteon("info " + out + "/knee.nrrd");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("size 64 x 64 x 24"), std::string::npos) << r.output;

  r = osteon("info " + out + "/knee-truth.seg.nrrd");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("patella"), std::string::npos) << r.output;

  r = osteon("convert " + out + "/knee-truth.seg.nrrd -o " + out + "/truth.nii.gz");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = osteon("info " + out + "/truth.nii.gz");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tibia"), std::string::npos) << "names survive through the colour table";
}

TEST(Cli, PhantomWithBothLegsHoldsEightBones) {
  test::TempDir dir;
  const std::string out = dir.path().string();
  CommandResult r = osteon("phantom --legs 2 --size 64,64,24 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = osteon("info " + out + "/knee.nrrd");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("size 128 x 64 x 24"), std::string::npos) << "x size is per leg: " << r.output;
  r = osteon("info " + out + "/knee-truth.seg.nrrd");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* bone : {"femur", "patella", "femur-left", "tibia-left", "fibula-left", "patella-left"})
    EXPECT_NE(r.output.find(bone), std::string::npos) << bone << ": " << r.output;
  EXPECT_EQ(osteon("phantom --legs 3 -o " + out).exit_code, 2);
}

TEST(Cli, PhantomWithAFractureWritesItsFragmentsAndTheirTruthReductions) {
  test::TempDir dir;
  const std::string out = dir.path().string();
  CommandResult r = osteon("phantom --fracture --size 96,96,60 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("knee-reduction.scene.json"), std::string::npos) << r.output;
  auto reductions = formats::readPlacements(dir / "knee-reduction.scene.json");
  ASSERT_TRUE(reductions) << reductions.error().message;
  ASSERT_EQ(reductions->size(), 2u);
  EXPECT_EQ((*reductions)[0].name, "tibia-lateral-fragment");
  EXPECT_EQ((*reductions)[1].name, "tibia-medial-fragment");
  EXPECT_GT(norm((*reductions)[0].pose.translation_mm), 1.0);  // the fragments were displaced
  r = osteon("info " + out + "/knee-truth.seg.nrrd");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("tibia-medial-fragment"), std::string::npos) << r.output;
  r = osteon("phantom --fracture --legs 2 -o " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("phantom.fracture: one knee only"), std::string::npos) << r.output;
}

TEST(Cli, PhantomVariantsAreNamedAndCheckedOnTheCommandLine) {
  test::TempDir dir;
  const std::string out = dir.path().string();
  CommandResult r = osteon("-v phantom --variant thin-cortex,contrast-vessel --size 64,64,24 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("phantom.cortex_thickness_scale = 0.4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("phantom.contrast_vessel = true"), std::string::npos) << r.output;
  r = osteon("phantom --variant brittle -o " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("brittle"), std::string::npos) << r.output;
}

TEST(Cli, QuietPrintsNothingOnSuccess) {
  test::TempDir dir;
  const CommandResult r = osteon("--quiet phantom --size 32,32,12 -o " + dir.path().string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, "");
}

TEST(Cli, LongWorkDrawsAProgressBarOnATerminal) {
  // `script` gives osteon a pseudo-terminal; the bar appears once work has run
  // for a second (generating this phantom takes a few).
  test::TempDir dir;
  const std::string command = std::string(OSTEON_EXECUTABLE) + " phantom --size 384,384,128 -o " + dir.path().string();
  const CommandResult r = run("script -qec '" + command + "' /dev/null < /dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("% phantom: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[#"), std::string::npos) << r.output;
}

TEST(Cli, VerbosePrintsTheParameters) {
  test::TempDir dir;
  const CommandResult r = osteon("-v phantom --size 32,32,12 -o " + dir.path().string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("phantom.seed = 1"), std::string::npos) << r.output;
}

TEST(Cli, CorruptInputExitsTwoWithoutACrash) {
  test::TempDir dir;
  test::writeBytes(dir / "x.nii.gz", "\x1f\x8b garbage");
  const CommandResult r = osteon("convert " + (dir / "x.nii.gz").string() + " -o " + (dir / "y.nrrd").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("x.nii.gz"), std::string::npos);
  EXPECT_EQ(test::listFolder(dir.path()), std::vector<std::string>{"x.nii.gz"});
}

TEST(Cli, DicomFolderWithTwoSeriesIsListedAndOneCanBeChosen) {
  test::TempDir dir;
  for (int k = 0; k < 3; ++k) {
    test::DicomSliceSpec s;
    s.position = {0, 0, 2.0 * k};
    s.series_uid = "1.2.3.30";
    test::writeDicomSlice(dir / ("a" + std::to_string(k) + ".dcm"), s);
  }
  test::DicomSliceSpec other;
  other.series_uid = "1.2.3.10";
  test::writeDicomSlice(dir / "b.dcm", other);

  CommandResult r = osteon("info " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("size 8 x 6 x 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1.2.3.10  1 slices"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning"), std::string::npos) << "says which series it read";

  r = osteon("info --series 1.2.3.10 " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("size 8 x 6 x 1"), std::string::npos) << r.output;

  // The studio takes --series as the other commands do (its warning tells the user to).
  std::ofstream(dir / "none.studio.json") << R"({"osteon_studio_script": 1, "steps": []})";
  r = osteon("studio --series 1.2.3.10 " + dir.path().string() + " --script " + (dir / "none.studio.json").string());
  EXPECT_NE(r.output.find("size 8 x 6 x 1"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("--series"), std::string::npos) << "no series to choose any more:\n" << r.output;
}

TEST(Cli, BrokenDicomSeriesExitsTwoNamingTheFile) {
  test::TempDir dir;
  for (int k = 0; k < 3; ++k) {
    test::DicomSliceSpec s;
    s.position = {0, 0, 2.0 * k};
    test::writeDicomSlice(dir / ("s" + std::to_string(k) + ".dcm"), s);
  }
  test::truncateFile(dir / "s1.dcm", 0.7);
  const CommandResult r = osteon("convert " + dir.path().string() + " -o " + (dir / "ct.nrrd").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s1.dcm"), std::string::npos) << r.output;
  EXPECT_EQ(countLines(r.output), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "ct.nrrd"));
}

TEST(Cli, StudioRefusesABadScriptNamingTheStepBeforeReadingTheCt) {
  test::TempDir dir;
  std::ofstream(dir / "ui.json") << R"({"osteon_studio_script": 1, "steps": [{"do": "find_seeds"}, {"do": "paint"}]})";
  const CommandResult bad = osteon("studio no-such-ct.nrrd --script " + (dir / "ui.json").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("ui.json: step 2 (paint): no 'at_lps_mm'"), std::string::npos) << bad.output;
  EXPECT_EQ(bad.output.find("no-such-ct"), std::string::npos) << bad.output;  // refused before the CT
  // Without a script the window would open, but a missing CT is refused first, by name.
  const CommandResult window = osteon("studio no-such-ct.nrrd");
  EXPECT_EQ(window.exit_code, 2);
  EXPECT_NE(window.output.find("no-such-ct.nrrd: no such file or folder"), std::string::npos) << window.output;
  EXPECT_EQ(countLines(window.output), 1) << window.output;
}

}  // namespace
}  // namespace osteon
