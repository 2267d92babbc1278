#pragma once
// Shared state of one osteon run, and the subcommands that use it.

#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>

#include "Console.h"
#include "Parameters.h"
#include "common/Expected.h"

namespace osteon::app {

struct RunContext {
  Console console;
  OsteonParameters params;
  config::ParameterRegistry registry;
  std::string config_file;               // --config; empty = defaultConfigPath()
  std::vector<std::string> assignments;  // --set key=value, in order

  // Overrides given through a subcommand's own options (e.g. --seed), applied
  // after the config file and --set: (key, value, option name).
  std::vector<std::tuple<std::string, std::string, std::string>> option_overrides;

  // Loads the config file, then applies --set and option overrides.
  Status resolveParameters();
};

// A subcommand's body, run after parsing and parameter resolution.
using CommandBody = std::function<Status(RunContext&)>;

// Each adds its subcommand to `cli`; the body to run is stored in `body` when the
// subcommand is chosen.
void addPhantomCommand(CLI::App& cli, RunContext& context, CommandBody& body);
void addInfoCommand(CLI::App& cli, RunContext& context, CommandBody& body);
void addConvertCommand(CLI::App& cli, RunContext& context, CommandBody& body);
void addSegmentCommand(CLI::App& cli, RunContext& context, CommandBody& body);
void addMeshCommand(CLI::App& cli, RunContext& context, CommandBody& body);
void addReportCommand(CLI::App& cli, RunContext& context, CommandBody& body);
void addViewCommand(CLI::App& cli, RunContext& context, CommandBody& body);
void addStudioCommand(CLI::App& cli, RunContext& context, CommandBody& body);
void addRunCommand(CLI::App& cli, RunContext& context, CommandBody& body);

// An option whose value overrides config key `key`, e.g. --seed → phantom.seed.
void addKeyOption(CLI::App& command, RunContext& context, const std::string& flag, const std::string& key,
                  const std::string& help);

}  // namespace osteon::app
