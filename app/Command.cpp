// The parts of a run shared by every subcommand: parameter resolution and
// options that stand for config keys.

#include "Command.h"

namespace osteon::app {

Status RunContext::resolveParameters() {
  if (!config_file.empty()) {
    if (Status s = registry.loadYamlFile(config_file); !s) return s;
    console.detail("config: " + config_file);
  } else if (auto path = defaultConfigPath()) {
    if (Status s = registry.loadYamlFile(*path); !s) return s;
    console.detail("config: " + path->string());
  } else {
    console.detail("config: no config file found; using built-in defaults");
  }
  for (const std::string& a : assignments)
    if (Status s = registry.setAssignment(a, "--set"); !s) return s;
  for (const auto& [key, value, option] : option_overrides)
    if (Status s = registry.set(key, value, option); !s) return s;
  return {};
}

void addKeyOption(CLI::App& command, RunContext& context, const std::string& flag, const std::string& key,
                  const std::string& help) {
  command.add_option_function<std::string>(
      flag,
      [&context, key, flag](const std::string& value) { context.option_overrides.emplace_back(key, value, flag); },
      help + " (config key " + key + ")");
}

}  // namespace osteon::app
