#pragma once
// Reads a TUM trajectory file (t x y z qx qy qz qw per line, t in seconds, '#' comments).

#include <string>
#include <vector>

#include "uavtrack/core/trajectory_error.hpp"

namespace uavtrack::pipeline {

struct TumTrajectory {
  std::vector<core::TimedPosition> poses;
  std::string error;  // empty on success; else the file, line number and what was expected
};

TumTrajectory read_tum(const std::string& path);
// Parses seconds with up to 9 decimals into ns exactly (no rounding through a double).
bool parse_seconds_ns(const std::string& text, core::TimeNs& out);

}  // namespace uavtrack::pipeline
