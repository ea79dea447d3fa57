#pragma once
// Typed commands, ACKs and messages of the control protocol that a Horizon host needs.
//
// Every type names its frame (kType, kSet, kId), its fixed payload size (kPayloadSize, without
// cmd_set/cmd_id), and writes or reads its payload. encode_message() frames one of them;
// decode_as<M>() reads an expected one from a decoded frame; decode_message() reads any of them.
// Values the host sets (modes, flags, UTC fields) are range-checked on decode; states the
// device reports (work state, return mode, rate) are passed through as received.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>
#include <variant>

#include "uavtrack/driver/byte_io.hpp"
#include "uavtrack/driver/control_frame.hpp"
#include "uavtrack/driver/protocol_constants.hpp"
#include "uavtrack/driver/result.hpp"
#include "uavtrack/driver/timestamp.hpp"

namespace uavtrack::driver {

namespace cmd_id {
// General set.
inline constexpr std::uint8_t kBroadcast = 0x00;
inline constexpr std::uint8_t kHandshake = 0x01;
inline constexpr std::uint8_t kQueryDeviceInfo = 0x02;
inline constexpr std::uint8_t kHeartbeat = 0x03;
inline constexpr std::uint8_t kSampling = 0x04;
inline constexpr std::uint8_t kCoordinateSystem = 0x05;
inline constexpr std::uint8_t kDisconnect = 0x06;
inline constexpr std::uint8_t kAbnormalStatus = 0x07;
// LiDAR set.
inline constexpr std::uint8_t kSetMode = 0x00;
inline constexpr std::uint8_t kWriteExtrinsics = 0x01;
inline constexpr std::uint8_t kReadExtrinsics = 0x02;
inline constexpr std::uint8_t kSetReturnMode = 0x06;
inline constexpr std::uint8_t kGetReturnMode = 0x07;
inline constexpr std::uint8_t kSetImuRate = 0x08;
inline constexpr std::uint8_t kGetImuRate = 0x09;
inline constexpr std::uint8_t kUtcSync = 0x0A;
}  // namespace cmd_id

enum class DeviceType : std::uint8_t {
  hub = 0,
  mid40 = 1,
  tele15 = 2,
  horizon = 3,
  mid70 = 6,
  avia = 7,
};
enum class WorkState : std::uint8_t {
  init = 0,
  normal = 1,
  power_saving = 2,
  standby = 3,
  error = 4,
};
enum class CoordinateSystem : std::uint8_t { cartesian = 0, spherical = 1 };
enum class LidarMode : std::uint8_t { normal = 1, power_saving = 2, standby = 3 };
enum class ReturnMode : std::uint8_t { first = 0, strongest = 1, dual = 2, triple = 3 };
enum class ImuRate : std::uint8_t { off = 0, hz200 = 1 };

// A command with no payload.
template <std::uint8_t Set, std::uint8_t Id>
struct EmptyCommand {
  static constexpr CmdType kType = CmdType::cmd;
  static constexpr std::uint8_t kSet = Set;
  static constexpr std::uint8_t kId = Id;
  static constexpr std::size_t kPayloadSize = 0;
  void write(ByteWriter& /*w*/) const {}
  static Result<EmptyCommand> read(ByteReader& /*r*/) { return EmptyCommand{}; }
  bool operator==(const EmptyCommand&) const = default;
};

// An ACK whose payload is only ret_code.
template <std::uint8_t Set, std::uint8_t Id>
struct RetCodeAck {
  static constexpr CmdType kType = CmdType::ack;
  static constexpr std::uint8_t kSet = Set;
  static constexpr std::uint8_t kId = Id;
  static constexpr std::size_t kPayloadSize = 1;
  std::uint8_t ret_code = protocol::kRetSuccess;
  void write(ByteWriter& w) const { w.put(ret_code); }
  static Result<RetCodeAck> read(ByteReader& r) { return RetCodeAck{r.get<std::uint8_t>()}; }
  bool operator==(const RetCodeAck&) const = default;
};

// ---- General set ----------------------------------------------------------------------------

// Device -> host while not connected. The device IP is the datagram's source address.
struct BroadcastMessage {
  static constexpr CmdType kType = CmdType::msg;
  static constexpr std::uint8_t kSet = cmd_set::kGeneral;
  static constexpr std::uint8_t kId = cmd_id::kBroadcast;
  static constexpr std::size_t kPayloadSize = 19;
  static constexpr std::size_t kMaxCodeLength = 15;

  // ASCII, NUL-terminated on devices; kept byte for byte as received (code() stops at 15).
  std::array<char, 16> broadcast_code{};
  DeviceType device_type = DeviceType::horizon;
  std::uint16_t reserved = 0;

  // The code up to its first NUL (at most 15 characters).
  [[nodiscard]] std::string_view code() const;
  // Sets the code; false (and unchanged) if longer than 15 characters.
  bool set_code(std::string_view code);

  void write(ByteWriter& w) const;
  static Result<BroadcastMessage> read(ByteReader& r);
  bool operator==(const BroadcastMessage&) const = default;
};

struct HandshakeRequest {
  static constexpr CmdType kType = unconfirmed::kHandshakeCmdType;
  static constexpr std::uint8_t kSet = cmd_set::kGeneral;
  static constexpr std::uint8_t kId = cmd_id::kHandshake;
  static constexpr std::size_t kPayloadSize = 10;

  std::array<std::uint8_t, 4> host_ip{};  // dotted order: 192.168.1.50 is {192, 168, 1, 50}
  std::uint16_t data_port = 0;
  std::uint16_t cmd_port = 0;
  std::uint16_t imu_port = 0;

  void write(ByteWriter& w) const;
  static Result<HandshakeRequest> read(ByteReader& r);
  bool operator==(const HandshakeRequest&) const = default;
};
using HandshakeAck = RetCodeAck<cmd_set::kGeneral, cmd_id::kHandshake>;

using QueryDeviceInfoRequest = EmptyCommand<cmd_set::kGeneral, cmd_id::kQueryDeviceInfo>;
struct QueryDeviceInfoAck {
  static constexpr CmdType kType = CmdType::ack;
  static constexpr std::uint8_t kSet = cmd_set::kGeneral;
  static constexpr std::uint8_t kId = cmd_id::kQueryDeviceInfo;
  static constexpr std::size_t kPayloadSize = 5;

  std::uint8_t ret_code = protocol::kRetSuccess;
  std::array<std::uint8_t, 4> firmware{};  // AA.BB.CC.DD

  void write(ByteWriter& w) const;
  static Result<QueryDeviceInfoAck> read(ByteReader& r);
  bool operator==(const QueryDeviceInfoAck&) const = default;
};

using HeartbeatRequest = EmptyCommand<cmd_set::kGeneral, cmd_id::kHeartbeat>;
struct HeartbeatAck {
  static constexpr CmdType kType = CmdType::ack;
  static constexpr std::uint8_t kSet = cmd_set::kGeneral;
  static constexpr std::uint8_t kId = cmd_id::kHeartbeat;
  static constexpr std::size_t kPayloadSize = 7;

  std::uint8_t ret_code = protocol::kRetSuccess;
  WorkState work_state = WorkState::normal;
  std::uint8_t feature = 0;  // bit 0: rain/fog suppression on
  // Initialisation progress while work_state is init, otherwise the status word (status_code.hpp).
  std::uint32_t ack_msg = 0;

  [[nodiscard]] bool rain_fog_suppression() const { return (feature & 0x01U) != 0; }

  void write(ByteWriter& w) const;
  static Result<HeartbeatAck> read(ByteReader& r);
  bool operator==(const HeartbeatAck&) const = default;
};

struct SamplingRequest {
  static constexpr CmdType kType = CmdType::cmd;
  static constexpr std::uint8_t kSet = cmd_set::kGeneral;
  static constexpr std::uint8_t kId = cmd_id::kSampling;
  static constexpr std::size_t kPayloadSize = 1;

  bool start = true;  // wire: 1 start, 0 stop

  void write(ByteWriter& w) const;
  static Result<SamplingRequest> read(ByteReader& r);
  bool operator==(const SamplingRequest&) const = default;
};
using SamplingAck = RetCodeAck<cmd_set::kGeneral, cmd_id::kSampling>;

struct CoordinateSystemRequest {
  static constexpr CmdType kType = CmdType::cmd;
  static constexpr std::uint8_t kSet = cmd_set::kGeneral;
  static constexpr std::uint8_t kId = cmd_id::kCoordinateSystem;
  static constexpr std::size_t kPayloadSize = 1;

  CoordinateSystem system = CoordinateSystem::cartesian;

  void write(ByteWriter& w) const;
  static Result<CoordinateSystemRequest> read(ByteReader& r);
  bool operator==(const CoordinateSystemRequest&) const = default;
};
using CoordinateSystemAck = RetCodeAck<cmd_set::kGeneral, cmd_id::kCoordinateSystem>;

using DisconnectRequest = EmptyCommand<cmd_set::kGeneral, cmd_id::kDisconnect>;
using DisconnectAck = RetCodeAck<cmd_set::kGeneral, cmd_id::kDisconnect>;

// Device -> host at 10 Hz while an error exists.
struct AbnormalStatusMessage {
  static constexpr CmdType kType = CmdType::msg;
  static constexpr std::uint8_t kSet = cmd_set::kGeneral;
  static constexpr std::uint8_t kId = cmd_id::kAbnormalStatus;
  static constexpr std::size_t kPayloadSize = 4;

  std::uint32_t status_code = 0;  // decode with decode_status_code()

  void write(ByteWriter& w) const;
  static Result<AbnormalStatusMessage> read(ByteReader& r);
  bool operator==(const AbnormalStatusMessage&) const = default;
};

// ---- LiDAR set ------------------------------------------------------------------------------

struct SetModeRequest {
  static constexpr CmdType kType = CmdType::cmd;
  static constexpr std::uint8_t kSet = cmd_set::kLidar;
  static constexpr std::uint8_t kId = cmd_id::kSetMode;
  static constexpr std::size_t kPayloadSize = 1;

  LidarMode mode = LidarMode::normal;

  void write(ByteWriter& w) const;
  static Result<SetModeRequest> read(ByteReader& r);
  bool operator==(const SetModeRequest&) const = default;
};
// ret_code 2 (protocol::kRetSwitching): the mode switch is in progress.
using SetModeAck = RetCodeAck<cmd_set::kLidar, cmd_id::kSetMode>;

// Mounting of the sensor: angles in degrees, offsets in millimetres.
struct Extrinsics {
  float roll_deg = 0.0F;
  float pitch_deg = 0.0F;
  float yaw_deg = 0.0F;
  std::int32_t x_mm = 0;
  std::int32_t y_mm = 0;
  std::int32_t z_mm = 0;
  bool operator==(const Extrinsics&) const = default;
};
inline constexpr std::size_t kExtrinsicsSize = 24;

struct WriteExtrinsicsRequest {
  static constexpr CmdType kType = CmdType::cmd;
  static constexpr std::uint8_t kSet = cmd_set::kLidar;
  static constexpr std::uint8_t kId = cmd_id::kWriteExtrinsics;
  static constexpr std::size_t kPayloadSize = kExtrinsicsSize;

  Extrinsics extrinsics;

  void write(ByteWriter& w) const;
  static Result<WriteExtrinsicsRequest> read(ByteReader& r);
  bool operator==(const WriteExtrinsicsRequest&) const = default;
};
using WriteExtrinsicsAck = RetCodeAck<cmd_set::kLidar, cmd_id::kWriteExtrinsics>;

using ReadExtrinsicsRequest = EmptyCommand<cmd_set::kLidar, cmd_id::kReadExtrinsics>;
struct ReadExtrinsicsAck {
  static constexpr CmdType kType = CmdType::ack;
  static constexpr std::uint8_t kSet = cmd_set::kLidar;
  static constexpr std::uint8_t kId = cmd_id::kReadExtrinsics;
  static constexpr std::size_t kPayloadSize = 1 + kExtrinsicsSize;

  std::uint8_t ret_code = protocol::kRetSuccess;
  Extrinsics extrinsics;

  void write(ByteWriter& w) const;
  static Result<ReadExtrinsicsAck> read(ByteReader& r);
  bool operator==(const ReadExtrinsicsAck&) const = default;
};

struct SetReturnModeRequest {
  static constexpr CmdType kType = CmdType::cmd;
  static constexpr std::uint8_t kSet = cmd_set::kLidar;
  static constexpr std::uint8_t kId = cmd_id::kSetReturnMode;
  static constexpr std::size_t kPayloadSize = 1;

  ReturnMode mode = ReturnMode::first;

  void write(ByteWriter& w) const;
  static Result<SetReturnModeRequest> read(ByteReader& r);
  bool operator==(const SetReturnModeRequest&) const = default;
};
using SetReturnModeAck = RetCodeAck<cmd_set::kLidar, cmd_id::kSetReturnMode>;

using GetReturnModeRequest = EmptyCommand<cmd_set::kLidar, cmd_id::kGetReturnMode>;
struct GetReturnModeAck {
  static constexpr CmdType kType = CmdType::ack;
  static constexpr std::uint8_t kSet = cmd_set::kLidar;
  static constexpr std::uint8_t kId = cmd_id::kGetReturnMode;
  static constexpr std::size_t kPayloadSize = 2;

  std::uint8_t ret_code = protocol::kRetSuccess;
  ReturnMode mode = ReturnMode::first;

  void write(ByteWriter& w) const;
  static Result<GetReturnModeAck> read(ByteReader& r);
  bool operator==(const GetReturnModeAck&) const = default;
};

struct SetImuRateRequest {
  static constexpr CmdType kType = CmdType::cmd;
  static constexpr std::uint8_t kSet = cmd_set::kLidar;
  static constexpr std::uint8_t kId = cmd_id::kSetImuRate;
  static constexpr std::size_t kPayloadSize = 1;

  ImuRate rate = ImuRate::hz200;

  void write(ByteWriter& w) const;
  static Result<SetImuRateRequest> read(ByteReader& r);
  bool operator==(const SetImuRateRequest&) const = default;
};
using SetImuRateAck = RetCodeAck<cmd_set::kLidar, cmd_id::kSetImuRate>;

using GetImuRateRequest = EmptyCommand<cmd_set::kLidar, cmd_id::kGetImuRate>;
struct GetImuRateAck {
  static constexpr CmdType kType = CmdType::ack;
  static constexpr std::uint8_t kSet = cmd_set::kLidar;
  static constexpr std::uint8_t kId = cmd_id::kGetImuRate;
  static constexpr std::size_t kPayloadSize = 2;

  std::uint8_t ret_code = protocol::kRetSuccess;
  ImuRate rate = ImuRate::off;

  void write(ByteWriter& w) const;
  static Result<GetImuRateAck> read(ByteReader& r);
  bool operator==(const GetImuRateAck&) const = default;
};

// Host -> device: the current UTC time (the fields of timestamp type 3).
struct UtcSyncRequest {
  static constexpr CmdType kType = CmdType::cmd;
  static constexpr std::uint8_t kSet = cmd_set::kLidar;
  static constexpr std::uint8_t kId = cmd_id::kUtcSync;
  static constexpr std::size_t kPayloadSize = 8;

  UtcTime utc;

  void write(ByteWriter& w) const;
  static Result<UtcSyncRequest> read(ByteReader& r);
  bool operator==(const UtcSyncRequest&) const = default;
};
using UtcSyncAck = RetCodeAck<cmd_set::kLidar, cmd_id::kUtcSync>;

// ---- Framing --------------------------------------------------------------------------------

// Every message decode_message() knows. HandshakeRequest precedes HandshakeAck so that an
// ACK-typed handshake request (see unconfirmed::kAcceptAckTypedHandshake) is found first.
using Message =
    std::variant<BroadcastMessage, HandshakeRequest, HandshakeAck, QueryDeviceInfoRequest,
                 QueryDeviceInfoAck, HeartbeatRequest, HeartbeatAck, SamplingRequest, SamplingAck,
                 CoordinateSystemRequest, CoordinateSystemAck, DisconnectRequest, DisconnectAck,
                 AbnormalStatusMessage, SetModeRequest, SetModeAck, WriteExtrinsicsRequest,
                 WriteExtrinsicsAck, ReadExtrinsicsRequest, ReadExtrinsicsAck, SetReturnModeRequest,
                 SetReturnModeAck, GetReturnModeRequest, GetReturnModeAck, SetImuRateRequest,
                 SetImuRateAck, GetImuRateRequest, GetImuRateAck, UtcSyncRequest, UtcSyncAck>;

// Largest payload of any message above.
inline constexpr std::size_t kMaxMessagePayload = 25;
// Largest encoded frame of any message above.
inline constexpr std::size_t kMaxMessageFrame = protocol::kFrameOverhead + kMaxMessagePayload;

// Whether `frame` carries message type M (by cmd_type, cmd_set and cmd_id).
template <class M>
bool frame_is(const FrameView& frame) {
  if (frame.cmd_set != M::kSet || frame.cmd_id != M::kId) return false;
  if (frame.cmd_type == M::kType) return true;
  if constexpr (std::is_same_v<M, HandshakeRequest>) {
    return unconfirmed::kAcceptAckTypedHandshake && frame.cmd_type == CmdType::ack &&
           frame.payload.size() == M::kPayloadSize;
  }
  return false;
}

// Reads message M from a decoded frame: unexpected_command if the frame carries another one,
// bad_payload_size, or bad_value from the payload check.
template <class M>
Result<M> decode_as(const FrameView& frame) {
  if (!frame_is<M>(frame)) return DecodeError::unexpected_command;
  if (frame.payload.size() != M::kPayloadSize) return DecodeError::bad_payload_size;
  ByteReader r(frame.payload);
  return M::read(r);
}

// Reads whichever known message the frame carries; unknown_command if none.
Result<Message> decode_message(const FrameView& frame);

// Frames message M with sequence number `seq` into `out`; returns the frame size.
template <class M>
Result<std::size_t, EncodeError> encode_message(std::span<std::uint8_t> out, std::uint16_t seq,
                                                const M& message) {
  static_assert(M::kPayloadSize <= kMaxMessagePayload);
  std::array<std::uint8_t, M::kPayloadSize> payload{};
  ByteWriter w(payload);
  message.write(w);
  return encode_control_frame(out, M::kType, seq, M::kSet, M::kId, payload);
}

// encode_message for a message held in the variant.
Result<std::size_t, EncodeError> encode_message(std::span<std::uint8_t> out, std::uint16_t seq,
                                                const Message& message);

}  // namespace uavtrack::driver
