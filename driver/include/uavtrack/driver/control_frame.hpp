#pragma once
// Control frames (commands, ACKs, messages): header, payload and both CRCs.
//
//   0 sof 0xAA | 1 version | 2 length u16 (whole frame) | 4 cmd_type | 5 seq u16 | 7 crc16
//   9 cmd_set | 10 cmd_id | 11 payload[n] | 11+n crc32 (over bytes 0 .. length-5)

#include <cstddef>
#include <cstdint>
#include <span>

#include "uavtrack/driver/protocol_constants.hpp"
#include "uavtrack/driver/result.hpp"

namespace uavtrack::driver {

// A decoded control frame. `payload` points into the datagram that was decoded.
struct FrameView {
  CmdType cmd_type = CmdType::cmd;
  std::uint16_t seq = 0;
  std::uint8_t cmd_set = 0;
  std::uint8_t cmd_id = 0;
  std::span<const std::uint8_t> payload;
};

// Validates and splits one datagram holding exactly one control frame.
// Checks, in order: sof, size for the header, version, header CRC16, length field (at least
// 15, at most 1400, equal to the datagram size), frame CRC32, cmd_type.
Result<FrameView> decode_control_frame(std::span<const std::uint8_t> datagram);

// Writes one control frame into `out`; returns the number of bytes written (15 + payload size).
Result<std::size_t, EncodeError> encode_control_frame(std::span<std::uint8_t> out, CmdType type,
                                                      std::uint16_t seq, std::uint8_t cmd_set,
                                                      std::uint8_t cmd_id,
                                                      std::span<const std::uint8_t> payload);

}  // namespace uavtrack::driver
