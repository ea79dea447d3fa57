#include "command_parser.hpp"

#include <cmath>
#include <cstdio>

namespace uavtrack::lcm_io {

namespace {

constexpr std::size_t kMaxSourceLength = 64;

// Empty when every component is finite and within [-limit, limit]; else the reason.
std::string check_vector(const double (&v)[3], double limit, const char* what, const char* unit) {
  static const char* const kAxis[3] = {"x", "y", "z"};
  char buf[160];
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) {
      std::snprintf(buf, sizeof buf, "%s.%s is not a finite number", what, kAxis[i]);
      return buf;
    }
    if (std::abs(v[i]) > limit) {
      std::snprintf(buf, sizeof buf, "%s.%s = %.3f %s is outside [-%g, %g]", what, kAxis[i], v[i],
                    unit, limit, limit);
      return buf;
    }
  }
  return {};
}

bool printable(const std::string& s) {
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) return false;
  }
  return true;
}

ParsedCommand refuse(std::string reason) {
  ParsedCommand p;
  p.refusal = std::move(reason);
  return p;
}

}  // namespace

ParsedCommand parse_command(const uavtrack::track_command_t& m, const CommandLimits& limits) {
  if (m.source.size() > kMaxSourceLength) {
    return refuse("source is longer than " + std::to_string(kMaxSourceLength) + " characters");
  }
  if (!printable(m.source)) return refuse("source holds control characters");

  Command c;
  c.source = m.source;
  switch (m.kind) {
    case uavtrack::track_command_t::KIND_START: {
      std::string why = check_vector(m.position, limits.max_abs_position_m, "position", "m");
      if (why.empty())
        why = check_vector(m.velocity, limits.max_abs_velocity_mps, "velocity", "m/s");
      if (!why.empty()) return refuse("start refused: " + why);
      c.kind = Command::Kind::start;
      c.position = {m.position[0], m.position[1], m.position[2]};
      c.velocity = {m.velocity[0], m.velocity[1], m.velocity[2]};
      break;
    }
    case uavtrack::track_command_t::KIND_RESET:
      c.kind = Command::Kind::reset;
      break;
    case uavtrack::track_command_t::KIND_SET_INIT_MODE:
      switch (m.init_mode) {
        case uavtrack::track_command_t::INIT_COMMAND:
          c.init_mode = InitMode::command;
          break;
        case uavtrack::track_command_t::INIT_POSITION:
          c.init_mode = InitMode::position;
          break;
        case uavtrack::track_command_t::INIT_DETECT:
          if (!limits.detect_available) {
            return refuse("init mode detect refused: automatic detection is not available");
          }
          c.init_mode = InitMode::detect;
          break;
        default:
          return refuse("unknown init mode " + std::to_string(m.init_mode) +
                        " (known: 0 command, 1 position, 2 detect)");
      }
      c.kind = Command::Kind::set_init_mode;
      break;
    default:
      return refuse("unknown command kind " + std::to_string(m.kind) +
                    " (known: 1 start, 2 reset, 3 set init mode)");
  }
  ParsedCommand p;
  p.command = std::move(c);
  return p;
}

std::string describe(const Command& c) {
  char buf[200];
  switch (c.kind) {
    case Command::Kind::start:
      std::snprintf(buf, sizeof buf,
                    "start at (%.2f, %.2f, %.2f) m, velocity (%.2f, %.2f, %.2f) m/s",
                    c.position.x(), c.position.y(), c.position.z(), c.velocity.x(), c.velocity.y(),
                    c.velocity.z());
      break;
    case Command::Kind::reset:
      std::snprintf(buf, sizeof buf, "reset");
      break;
    case Command::Kind::set_init_mode:
      std::snprintf(buf, sizeof buf, "init mode %s", to_string(c.init_mode));
      break;
  }
  std::string out = buf;
  if (!c.source.empty()) out += " from " + c.source;
  return out;
}

}  // namespace uavtrack::lcm_io
