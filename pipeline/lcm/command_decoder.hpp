#pragma once
// Decoding of a track_command_t from untrusted bytes (any host that reaches the multicast group
// can send them). The layout is checked before lcm-gen's decoder sees the bytes: that decoder
// throws std::length_error for a string length of 0 or a negative one, and trusts every length.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <uavtrack/track_command_t.hpp>

namespace uavtrack::lcm_io {

struct DecodedCommand {
  std::optional<uavtrack::track_command_t> message;  // set when the bytes are a command
  std::string error;                                 // why not, otherwise
};

// The bytes of one LCM message on the command channel. Never throws.
DecodedCommand decode_command(std::span<const std::uint8_t> bytes) noexcept;

}  // namespace uavtrack::lcm_io
