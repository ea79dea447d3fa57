#pragma once
// Helpers shared by the session and emulator tests: a sink that records datagrams, frames of
// the device side, and a minimal device that acknowledges whatever it is sent.

#include <array>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "uavtrack/driver/commands.hpp"
#include "uavtrack/driver/data_packet.hpp"
#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::driver::test {

struct Datagram {
  Endpoint to;
  std::vector<std::uint8_t> bytes;
};

class RecordingSink final : public DatagramSink {
 public:
  void send(const Endpoint& to, std::span<const std::uint8_t> datagram) override {
    sent.push_back({to, {datagram.begin(), datagram.end()}});
  }
  std::vector<Datagram> take() {
    std::vector<Datagram> out;
    out.swap(sent);
    return out;
  }
  std::vector<Datagram> sent;
};

struct Sent {
  Endpoint to;
  std::uint16_t seq = 0;
  Message message;
};

// Decodes a recorded control frame; fails the test if it is not one.
inline Sent decode_sent(const Datagram& d) {
  const auto frame = decode_control_frame(d.bytes);
  REQUIRE(frame.has_value());
  auto message = decode_message(*frame);
  REQUIRE(message.has_value());
  return {d.to, frame->seq, *message};
}

template <class M>
std::vector<std::uint8_t> frame_of(const M& message, std::uint16_t seq = 0) {
  std::array<std::uint8_t, kMaxMessageFrame> out{};
  const auto n = encode_message(out, seq, message);
  REQUIRE(n.has_value());
  return {out.begin(), out.begin() + static_cast<std::ptrdiff_t>(*n)};
}

inline std::vector<std::uint8_t> broadcast_frame(std::string_view code,
                                                 DeviceType type = DeviceType::horizon) {
  BroadcastMessage b;
  REQUIRE(b.set_code(code));
  b.device_type = type;
  return frame_of(b);
}

// A full type-2 packet stamped `time_ns`; point i at (i + 1, 0.5, -0.25) m.
inline std::vector<std::uint8_t> point_packet(std::int64_t time_ns,
                                              TimestampType ts = TimestampType::none,
                                              std::uint32_t status = 0) {
  const auto header = make_packet_header(DataType::extended_cartesian, ts, time_ns, status);
  REQUIRE(header.has_value());
  std::array<core::Point, 96> points{};
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i].x = static_cast<float>(i + 1);
    points[i].y = 0.5F;
    points[i].z = -0.25F;
    points[i].reflectivity = static_cast<std::uint8_t>(i);
  }
  std::vector<std::uint8_t> out(kMaxDataPacketSize);
  const auto n = encode_point_packet(out, *header, points);
  REQUIRE(n.has_value());
  out.resize(*n);
  return out;
}

inline std::vector<std::uint8_t> imu_packet(std::int64_t time_ns) {
  const auto header = make_packet_header(DataType::imu, TimestampType::none, time_ns);
  REQUIRE(header.has_value());
  std::vector<std::uint8_t> out(64);
  const auto n = encode_imu_packet(out, *header, ImuSample{{0.1F, 0.2F, 0.3F}, {0.0F, 0.0F, 1.0F}});
  REQUIRE(n.has_value());
  out.resize(*n);
  return out;
}

inline Extrinsics test_extrinsics() { return {1.5F, -2.0F, 90.0F, 100, -200, 300}; }

// The successful ACK a device would send for a command; nullopt for anything else.
inline std::optional<std::vector<std::uint8_t>> ack_for(const Sent& s, std::uint32_t status = 0) {
  return std::visit(
      [&](const auto& m) -> std::optional<std::vector<std::uint8_t>> {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, HandshakeRequest>) {
          return frame_of(HandshakeAck{}, s.seq);
        } else if constexpr (std::is_same_v<M, QueryDeviceInfoRequest>) {
          return frame_of(QueryDeviceInfoAck{0, {6, 10, 0, 0}}, s.seq);
        } else if constexpr (std::is_same_v<M, HeartbeatRequest>) {
          return frame_of(HeartbeatAck{0, WorkState::normal, 0, status}, s.seq);
        } else if constexpr (std::is_same_v<M, SamplingRequest>) {
          return frame_of(SamplingAck{}, s.seq);
        } else if constexpr (std::is_same_v<M, CoordinateSystemRequest>) {
          return frame_of(CoordinateSystemAck{}, s.seq);
        } else if constexpr (std::is_same_v<M, SetReturnModeRequest>) {
          return frame_of(SetReturnModeAck{}, s.seq);
        } else if constexpr (std::is_same_v<M, SetImuRateRequest>) {
          return frame_of(SetImuRateAck{}, s.seq);
        } else if constexpr (std::is_same_v<M, ReadExtrinsicsRequest>) {
          return frame_of(ReadExtrinsicsAck{0, test_extrinsics()}, s.seq);
        } else if constexpr (std::is_same_v<M, DisconnectRequest>) {
          return frame_of(DisconnectAck{}, s.seq);
        } else {
          return std::nullopt;
        }
      },
      s.message);
}

template <class M>
bool holds(const Sent& s) {
  return std::holds_alternative<M>(s.message);
}

}  // namespace uavtrack::driver::test
