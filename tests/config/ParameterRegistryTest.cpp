#include <gtest/gtest.h>

#include "config/ParameterRegistry.h"

namespace osteon::config {
namespace {

struct Params {
  int iterations = 5;
  double sigma = 1.5;
  Index3 size{8, 8, 8};
  Vec3 spacing{1, 1, 1};
  bool fast = false;
  std::string method = "squares";
  uint64_t seed = 1;
};

class ParameterRegistryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    r.add("smooth.iterations", &p.iterations, 0, 100, "iterations");
    r.add("smooth.sigma", &p.sigma, 0.0, 10.0, "sigma, mm");
    r.add("phantom.size", &p.size, 8, 4096, "voxels");
    r.add("phantom.spacing", &p.spacing, 0.0, 10.0, "mm");
    r.add("phantom.fast", &p.fast, "fast mode");
    r.add("contour.method", &p.method, {"squares", "tracking"}, "contour method");
    r.add("phantom.seed", &p.seed, 0, UINT64_MAX, "seed");
  }
  Params p;
  ParameterRegistry r;
};

TEST_F(ParameterRegistryTest, YamlSectionsFlattenToDottedKeys) {
  ASSERT_TRUE(
      r.loadYamlText("smooth:\n  iterations: 12\n  sigma: 0.25\nphantom:\n  size: [16, 32, 64]\n"
                     "  spacing: [0.5, 0.5, 2]\n  fast: yes\ncontour:\n  method: tracking\n",
                     "test.yaml"));
  EXPECT_EQ(p.iterations, 12);
  EXPECT_DOUBLE_EQ(p.sigma, 0.25);
  EXPECT_EQ(p.size, (Index3{16, 32, 64}));
  EXPECT_EQ(p.spacing, (Vec3{0.5, 0.5, 2}));
  EXPECT_TRUE(p.fast);
  EXPECT_EQ(p.method, "tracking");
}

TEST_F(ParameterRegistryTest, UnknownKeyIsAnErrorNamingTheKeyAndTheFile) {
  Status s = r.loadYamlText("smooth:\n  iteratoins: 3\n", "cfg.yaml");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().kind, ErrorKind::BadInput);
  EXPECT_NE(s.error().message.find("cfg.yaml"), std::string::npos);
  EXPECT_NE(s.error().message.find("smooth.iteratoins"), std::string::npos);
  EXPECT_NE(s.error().message.find("smooth.iterations"), std::string::npos) << "lists the known keys";
}

TEST_F(ParameterRegistryTest, OutOfRangeValuesNameTheKeyAndTheRange) {
  Status s = r.set("smooth.iterations", "101", "--set");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("smooth.iterations"), std::string::npos);
  EXPECT_NE(s.error().message.find("[0, 100]"), std::string::npos);
  EXPECT_EQ(p.iterations, 5) << "a refused value leaves the old one";
  EXPECT_FALSE(r.set("smooth.sigma", "-0.1", "--set"));
  EXPECT_FALSE(r.set("phantom.size", "8,8,4", "--set"));
  EXPECT_FALSE(r.set("phantom.seed", "-1", "--set"));
}

TEST_F(ParameterRegistryTest, MalformedValuesAreRefused) {
  EXPECT_FALSE(r.set("smooth.iterations", "3.5", "x"));
  EXPECT_FALSE(r.set("smooth.iterations", "ten", "x"));
  EXPECT_FALSE(r.set("smooth.sigma", "1mm", "x"));
  EXPECT_FALSE(r.set("phantom.size", "8,8", "x"));
  EXPECT_FALSE(r.set("phantom.fast", "maybe", "x"));
  Status s = r.set("contour.method", "magic", "x");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("squares, tracking"), std::string::npos);
}

TEST_F(ParameterRegistryTest, AssignmentsOverrideLikeTheCommandLine) {
  ASSERT_TRUE(r.setAssignment("smooth.sigma=2.5", "--set"));
  EXPECT_DOUBLE_EQ(p.sigma, 2.5);
  ASSERT_TRUE(r.setAssignment("phantom.size=10,20,30", "--set"));
  EXPECT_EQ(p.size, (Index3{10, 20, 30}));
  EXPECT_FALSE(r.setAssignment("no-equals-sign", "--set"));
  EXPECT_FALSE(r.setAssignment("=3", "--set"));
}

TEST_F(ParameterRegistryTest, InvalidYamlGivesTheLine) {
  Status s = r.loadYamlText("smooth:\n  iterations: [1, 2\n", "bad.yaml");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("bad.yaml:"), std::string::npos);
  EXPECT_FALSE(r.loadYamlText("- a\n- b\n", "list.yaml"));
  EXPECT_FALSE(r.loadYamlText("smooth:\n  iterations:\n", "empty-value.yaml"));
}

TEST_F(ParameterRegistryTest, DescribeListsEveryKeyWithItsValue) {
  const std::string text = r.describe();
  for (const std::string& key : r.keys()) EXPECT_NE(text.find(key + " = "), std::string::npos) << key;
  EXPECT_EQ(r.valueText("phantom.size"), "8,8,8");
  EXPECT_TRUE(r.has("smooth.sigma"));
  EXPECT_FALSE(r.has("smooth"));
}

}  // namespace
}  // namespace osteon::config
