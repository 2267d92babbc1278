// osteon: CT to labelled, closed bone models. Exit codes: 0 success, 2 bad input
// or usage, 1 internal failure, 3 a check failed, 4 written with bones missing.

#include <exception>
#include <iostream>
#include <string_view>

#include "Command.h"

namespace osteon::app {
namespace {

// The first word that is neither an option nor the value of a global option, if
// it names no subcommand: "unknown command 'frobnicate' (phantom, info, …)". CLI11
// itself would only say that a subcommand is required.
std::string unknownCommand(const CLI::App& cli, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--config" || arg == "--set") {
      ++i;
      continue;
    }
    if (arg.empty() || arg[0] == '-') continue;
    std::string names;
    for (const CLI::App* command : cli.get_subcommands([](const CLI::App*) { return true; })) {
      if (command->get_name() == arg) return "";
      names += (names.empty() ? "" : ", ") + command->get_name();
    }
    return "unknown command '" + std::string(arg) + "' (" + names + ")";
  }
  return "";
}

}  // namespace

int run(int argc, char** argv) {
  RunContext context;
  registerParameters(context.registry, context.params);

  CLI::App cli{"Osteon: CT scans to separate, labelled, closed 3D bone models.", "osteon"};
  cli.require_subcommand(1);
  cli.fallthrough();
  bool quiet = false, verbose = false;
  cli.add_flag("-q,--quiet", quiet, "print only warnings and errors");
  cli.add_flag("-v,--verbose", verbose, "print parameters and details of each stage");
  cli.add_option("--config", context.config_file, "YAML parameter file (default: config/osteon.yaml)");
  cli.add_option("--set", context.assignments, "override a config key, e.g. --set phantom.seed=7 (repeatable)");
  cli.add_flag_callback(
      "--list-keys",
      [&] {
        std::cout << context.registry.describe();
        throw CLI::Success();
      },
      "print every config key with its default and help, and exit");
  cli.add_flag_callback(
      "--print-config",
      [&] {
        std::cout << configFileText(context.registry);
        throw CLI::Success();
      },
      "print a config file of every key with its default and help (config/osteon.yaml), and exit");

  CommandBody body;
  addPhantomCommand(cli, context, body);
  addInfoCommand(cli, context, body);
  addConvertCommand(cli, context, body);
  addSegmentCommand(cli, context, body);
  addMeshCommand(cli, context, body);
  addReportCommand(cli, context, body);
  addViewCommand(cli, context, body);
  addStudioCommand(cli, context, body);
  addRunCommand(cli, context, body);

  if (const std::string unknown = unknownCommand(cli, argc, argv); !unknown.empty()) {
    context.console.error(unknown);
    return 2;
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return 2;
  }
  context.console.verbosity = quiet ? Verbosity::Quiet : verbose ? Verbosity::Verbose : Verbosity::Normal;

  Status status = context.resolveParameters();
  if (status) {
    context.console.detail("parameters:\n" + context.registry.describe());
    status = body(context);
  }
  context.console.endProgress();
  if (!status) {
    context.console.error(status.error().message);
    switch (status.error().kind) {
      case ErrorKind::BadInput:
        return 2;
      case ErrorKind::CheckFailed:
        return 3;
      case ErrorKind::PartlyWritten:
        return 4;
      case ErrorKind::Internal:
        break;
    }
    return 1;
  }
  return 0;
}

}  // namespace osteon::app

int main(int argc, char** argv) {
  try {
    return osteon::app::run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "osteon: error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "osteon: error: internal failure: " << e.what() << '\n';
  }
  return 1;
}
