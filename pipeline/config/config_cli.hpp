#pragma once
// The command-line options of `uavtrack run` that concern the configuration, with CLI11.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "daemon_config.hpp"
#include "logging.hpp"

namespace uavtrack::config {

// Where the installed configuration lives (set by the build from the install prefix).
const char* default_config_path();

struct ConfigArgs {
  std::string path = default_config_path();
  std::vector<std::string> sets;  // --set KEY=VALUE, in order
  std::string log_level;          // --log-level; "" keeps the file's log.level
  bool check_only = false;        // --check-config
  bool print = false;             // --print-config
};

// Adds --config/-c, --set (repeatable), --log-level, --check-config and --print-config.
void add_config_options(CLI::App& app, ConfigArgs& args);

// The overrides the arguments stand for: every --set, then --log-level as log.level=LEVEL.
std::vector<std::string> overrides_of(const ConfigArgs& args);

// Loads path with the overrides of args; errors as load_config gives them.
LoadResult load_config(const ConfigArgs& args);

}  // namespace uavtrack::config
