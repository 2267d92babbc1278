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
    // Walk the dotted key down the nested maps: segmentation.smoothing.mode.
    YAML::Node node = YAML::Clone(root);
    bool present = true;
    for (size_t begin = 0; present;) {
      const size_t dot = key.find('.', begin);
      const std::string part = key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
      present = node.IsMap() && node[part];
      if (present) node = node[part];
      if (dot == std::string::npos) break;
      begin = dot + 1;
    }
    EXPECT_TRUE(present) << key << " is missing from config/osteon.yaml";
    EXPECT_EQ(loaded.valueText(key), built_in.valueText(key)) << key;
  }
}

TEST(DefaultConfig, IsWhatTheRegistryWritesSoEachMeaningIsWrittenOnce) {
  OsteonParameters defaults;
  config::ParameterRegistry registry;
  registerParameters(registry, defaults);
  auto text = readTextFile(OSTEON_CONFIG_FILE);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, configFileText(registry))
      << "config/osteon.yaml differs from the registry: build/app/osteon --print-config > config/osteon.yaml";
  // And it reads back to the same values.
  OsteonParameters reread;
  config::ParameterRegistry loaded;
  registerParameters(loaded, reread);
  ASSERT_TRUE(loaded.loadYamlText(configFileText(registry), "generated"));
  for (const std::string& key : registry.keys()) EXPECT_EQ(loaded.valueText(key), registry.valueText(key)) << key;
}

}  // namespace
}  // namespace osteon::app
