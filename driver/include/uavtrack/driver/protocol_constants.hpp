#pragma once
// Fixed numbers of the Livox SDK v1 wire protocol, and, in namespace `unconfirmed`, the choices
// we made where the protocol's sources are silent or disagree. Anything that must be verified on
// hardware lives in that namespace and nowhere else.

#include <cstddef>
#include <cstdint>

namespace uavtrack::driver {

// Control-frame cmd_type byte.
enum class CmdType : std::uint8_t {
  cmd = 0,  // command, needs an ACK
  ack = 1,  // reply to a command, echoes its seq_num
  msg = 2,  // message, no reply
};

// Control-frame cmd_set byte.
namespace cmd_set {
inline constexpr std::uint8_t kGeneral = 0x00;
inline constexpr std::uint8_t kLidar = 0x01;
inline constexpr std::uint8_t kHub = 0x02;
}  // namespace cmd_set

namespace protocol {

// Control frames.
inline constexpr std::uint8_t kSof = 0xAA;
inline constexpr std::uint8_t kControlVersion = 0x01;
inline constexpr std::size_t kFrameHeaderSize = 9;      // sof .. crc16
inline constexpr std::size_t kFramePayloadOffset = 11;  // after cmd_set and cmd_id
inline constexpr std::size_t kFrameCrc32Size = 4;
inline constexpr std::size_t kFrameOverhead = kFramePayloadOffset + kFrameCrc32Size;  // 15
inline constexpr std::size_t kMaxFrameLength = 1400;
inline constexpr std::size_t kMaxFramePayload = kMaxFrameLength - kFrameOverhead;

// CRC seeds as the protocol states them (see crc.hpp for how they are applied).
inline constexpr std::uint16_t kCrc16Seed = 0x4C49;
inline constexpr std::uint32_t kCrc32Seed = 0x564F580A;

// Data packets.
inline constexpr std::uint8_t kDataPacketVersion = 5;
inline constexpr std::size_t kDataHeaderSize = 18;

// Ports.
inline constexpr std::uint16_t kDeviceCmdPort = 65000;
inline constexpr std::uint16_t kHostBroadcastPort = 55000;
inline constexpr std::uint16_t kSdkCmdPortBase = 55500;   // + n for the n-th device
inline constexpr std::uint16_t kSdkDataPortBase = 56000;  // + n; IMU shares it
// The host's ports for the first device: the defaults of the configuration, the command line
// and the capture filter.
inline constexpr std::uint16_t kHostCmdPort = kSdkCmdPortBase + 1;
inline constexpr std::uint16_t kHostDataPort = kSdkDataPortBase + 1;

// Point timing by firing rate.
inline constexpr std::int64_t kOneLinePointIntervalNs = 10'000;  // Mid-40/70: 100 k points/s
inline constexpr std::int64_t kSixLinePointIntervalNs = 4'167;   // Horizon/Tele/Avia: 240 k/s

// ACK ret_code values.
inline constexpr std::uint8_t kRetSuccess = 0;
inline constexpr std::uint8_t kRetFail = 1;
inline constexpr std::uint8_t kRetSwitching = 2;  // Set Mode only

}  // namespace protocol

// Choices not confirmed by the sources or on hardware.
namespace unconfirmed {

// We send the handshake as a CMD (S3, S6). The Livox SDK sends it with cmd_type ACK.
inline constexpr CmdType kHandshakeCmdType = CmdType::cmd;
// When decoding, also accept a handshake request that arrives with cmd_type ACK (the SDK's
// quirk); it is told apart from the handshake ACK by its 10-byte payload.
inline constexpr bool kAcceptAckTypedHandshake = true;

// Time between consecutive dual-return records (S5); S6 uses 2083 ns instead.
inline constexpr std::int64_t kDualRecordIntervalNs = 4'167;
// Time between consecutive triple-return records: assumed the same firing period.
inline constexpr std::int64_t kTripleRecordIntervalNs = 4'167;

// Largest raw 64-bit timestamp we accept: leaves room for per-point offsets without overflow.
inline constexpr std::uint64_t kMaxRawTimestampNs = 0x7FFF'FFFF'0000'0000ULL;

}  // namespace unconfirmed

}  // namespace uavtrack::driver
