#pragma once
// Checks a track_command_t field by field: a command is either valid as a whole or refused with
// the reason, and a refused command changes nothing.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <uavtrack/track_command_t.hpp>

#include "status_message.hpp"

namespace uavtrack::lcm_io {

struct CommandLimits {
  double max_abs_position_m = 500.0;   // per axis
  double max_abs_velocity_mps = 50.0;  // per axis
  bool detect_available = false;       // INIT_DETECT is accepted only when detection exists
};

struct Command {
  enum class Kind { start, reset, set_init_mode };
  Kind kind = Kind::reset;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // start
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // start
  InitMode init_mode = InitMode::command;              // set_init_mode
  std::string source;
};

struct ParsedCommand {
  std::optional<Command> command;  // set when accepted
  std::string refusal;             // why not, when refused
  bool ok() const { return command.has_value(); }
};

ParsedCommand parse_command(const uavtrack::track_command_t& m, const CommandLimits& limits);

// One line for people: "start at (1.00, 2.00, 3.00) m, velocity (0.00, 0.00, 0.00) m/s from gcs".
std::string describe(const Command& c);

}  // namespace uavtrack::lcm_io
