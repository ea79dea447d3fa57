#pragma once
// -c/--config and --set, the same on every command that reads the daemon's configuration
// (replay, detect, eval, calibrate; `run` adds its own on top, config_cli.hpp). Without a file the
// built-in defaults are the base the overrides apply to.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "daemon_config.hpp"

namespace uavtrack::config {

struct CommandConfigArgs {
  std::string path;               // -c/--config; "": the built-in defaults
  std::vector<std::string> sets;  // --set KEY=VALUE, in order
  bool given() const { return !path.empty() || !sets.empty(); }
};

// what: which parts of the configuration the command uses, for the option's help.
void add_command_config_options(CLI::App& cmd, CommandConfigArgs& args, const std::string& what);

// The file (or the defaults) with the overrides; errors as load_config gives them.
LoadResult load_command_config(const CommandConfigArgs& args);

}  // namespace uavtrack::config
