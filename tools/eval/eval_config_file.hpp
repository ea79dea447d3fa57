#pragma once
// The daemon's configuration file as the base of an evaluation: the tracker, the scan cut and the
// data port that every run starts from (`uavtrack eval --config`, `uavtrack calibrate --config`).

#include <optional>
#include <string>

#include "daemon_config.hpp"
#include "eval_runner.hpp"

namespace uavtrack::eval {

// Loads `path` into q's base; the file's whole configuration, or nullopt after printing
// "COMMAND: the problem" to stderr.
std::optional<config::DaemonConfig> apply_config_file(const std::string& path, const char* command,
                                                      EvalRequest& q);

}  // namespace uavtrack::eval
