#include "uavtrack/driver/control_frame.hpp"

#include <cstring>

#include "uavtrack/driver/byte_io.hpp"
#include "uavtrack/driver/crc.hpp"

namespace uavtrack::driver {

namespace {
constexpr std::size_t kLengthOffset = 2;
constexpr std::size_t kCmdTypeOffset = 4;
constexpr std::size_t kSeqOffset = 5;
constexpr std::size_t kCrc16Offset = 7;
constexpr std::size_t kCmdSetOffset = 9;
constexpr std::size_t kCmdIdOffset = 10;
constexpr std::uint8_t kMaxCmdType = static_cast<std::uint8_t>(CmdType::msg);
}  // namespace

Result<FrameView> decode_control_frame(std::span<const std::uint8_t> datagram) {
  using namespace protocol;
  if (datagram.empty()) return DecodeError::truncated;
  if (datagram[0] != kSof) return DecodeError::bad_sof;
  if (datagram.size() < kFrameHeaderSize) return DecodeError::truncated;
  if (datagram[1] != kControlVersion) return DecodeError::bad_version;
  // CRC16 over the header including its own CRC is zero exactly when the CRC checks.
  if (crc16(datagram.first(kFrameHeaderSize)) != 0) return DecodeError::bad_header_crc;

  const std::size_t length = load_le<std::uint16_t>(datagram.data() + kLengthOffset);
  if (length < kFrameOverhead || length > kMaxFrameLength) return DecodeError::length_mismatch;
  if (datagram.size() < length) return DecodeError::truncated;
  if (datagram.size() > length) return DecodeError::length_mismatch;

  const std::size_t crc_at = length - kFrameCrc32Size;
  if (crc32(datagram.first(crc_at)) != load_le<std::uint32_t>(datagram.data() + crc_at)) {
    return DecodeError::bad_frame_crc;
  }
  const std::uint8_t type = datagram[kCmdTypeOffset];
  if (type > kMaxCmdType) return DecodeError::unknown_type;

  FrameView frame;
  frame.cmd_type = static_cast<CmdType>(type);
  frame.seq = load_le<std::uint16_t>(datagram.data() + kSeqOffset);
  frame.cmd_set = datagram[kCmdSetOffset];
  frame.cmd_id = datagram[kCmdIdOffset];
  frame.payload = datagram.subspan(kFramePayloadOffset, crc_at - kFramePayloadOffset);
  return frame;
}

Result<std::size_t, EncodeError> encode_control_frame(std::span<std::uint8_t> out, CmdType type,
                                                      std::uint16_t seq, std::uint8_t cmd_set,
                                                      std::uint8_t cmd_id,
                                                      std::span<const std::uint8_t> payload) {
  using namespace protocol;
  if (payload.size() > kMaxFramePayload) return EncodeError::payload_too_large;
  const std::size_t length = kFrameOverhead + payload.size();
  if (out.size() < length) return EncodeError::buffer_too_small;

  std::uint8_t* p = out.data();
  p[0] = kSof;
  p[1] = kControlVersion;
  store_le<std::uint16_t>(p + kLengthOffset, static_cast<std::uint16_t>(length));
  p[kCmdTypeOffset] = static_cast<std::uint8_t>(type);
  store_le<std::uint16_t>(p + kSeqOffset, seq);
  store_le<std::uint16_t>(p + kCrc16Offset, crc16(out.first(kCrc16Offset)));
  p[kCmdSetOffset] = cmd_set;
  p[kCmdIdOffset] = cmd_id;
  if (!payload.empty()) std::memcpy(p + kFramePayloadOffset, payload.data(), payload.size());
  const std::size_t crc_at = length - kFrameCrc32Size;
  store_le<std::uint32_t>(p + crc_at, crc32(out.first(crc_at)));
  return length;
}

}  // namespace uavtrack::driver
