#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "Parameters.h"
#include "common/TextFile.h"

namespace osteon::app {
namespace {

TEST(DefaultConfig, LoadsWithoutErrors) {
  OsteonParameters params;
  config::ParameterRegistry registry;
  registerParameters(registry, params);
  Status s = registry.loadYamlFile(OSTEON_CONFIG_FILE);
  ASSERT_TRUE(s) << s.error().message;
}

TEST(DefaultConfig, ListsEveryKeyWithTheBuiltInDefault) {
  // The file documents every parameter, and its values are the in-class
  // defaults, so running without a config file gives the same results.
  OsteonParameters defaults, from_file;
  config::ParameterRegistry built_in, loaded;
  registerParameters(built_in, defaults);
  registerParameters(loaded, from_file);
  ASSERT_TRUE(loaded.loadYamlFile(OSTEON_CONFIG_FILE));
  auto text = readTextFile(OSTEON_CONFIG_FILE);
  ASSERT_TRUE(text);
  const YAML::Node root = YAML::Load(*text);
  for (const std::string& key : built_in.keys()) {
    const std::string section = key.substr(0, key.find('.')), name = key.substr(key.find('.') + 1);
    EXPECT_TRUE(root[section] && root[section][name]) << key << " is missing from config/osteon.yaml";
    EXPECT_EQ(loaded.valueText(key), built_in.valueText(key)) << key;
  }
}

}  // namespace
}  // namespace osteon::app
