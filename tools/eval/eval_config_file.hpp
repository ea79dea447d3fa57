#pragma once
// The daemon's configuration file as the base of an evaluation: the tracker, the scan cut and the
// data port that every run starts from (`uavtrack eval --config`, `uavtrack calibrate --config`).

#include <optional>
#include <string>

#include "command_config.hpp"
#include "eval_runner.hpp"

namespace uavtrack::eval {

// Loads the configuration (-c/--config and --set) into q's base; its whole configuration, or
// nullopt after printing "COMMAND: the problem" to stderr.
std::optional<config::DaemonConfig> apply_config_file(const config::CommandConfigArgs& args,
                                                      const char* command, EvalRequest& q);

}  // namespace uavtrack::eval
