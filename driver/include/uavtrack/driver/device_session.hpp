#pragma once
// One Livox device over UDP: SessionLogic driven by Boost.Asio sockets on a thread of its own, and
// the data socket read on a second thread (detail::DatagramReader).
//
// Sockets: a broadcast listener (broadcast_bind:broadcast_port), a command socket bound to
// cmd_port (handshake, commands, heartbeats, their ACKs and pushed messages), and a data socket
// on data_port with a large receive buffer (point and IMU packets, told apart by data type).
// Port 0 binds an ephemeral port; the bound ports are what the handshake announces.
//
// Point packets are decoded into the caller's point buffer and handed to on_points from the data
// thread, as are on_imu and on_datagram; nothing is allocated per packet. on_event runs on the
// session's thread. Callbacks must not block for long.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/session_logic.hpp"

namespace uavtrack::driver {

struct DeviceSessionConfig {
  SessionConfig session;
  std::string broadcast_bind = "0.0.0.0";
  std::uint16_t broadcast_port = protocol::kHostBroadcastPort;
  std::string host_bind = "0.0.0.0";  // address of the command and data sockets
  std::uint16_t cmd_port = protocol::kHostCmdPort;
  std::uint16_t data_port = protocol::kHostDataPort;
  int receive_buffer_bytes = 8 * 1024 * 1024;  // SO_RCVBUF of the data socket (a request)
  Millis tick{20};                             // timer period of SessionLogic::poll
};

struct DeviceSessionCallbacks {
  // A decoded point packet; `points` is the first point_count entries of the point buffer.
  std::function<void(const PointPacket& packet, std::span<const core::Point> points)> on_points;
  std::function<void(const ImuPacket& packet)> on_imu;
  std::function<void(const SessionEvent& event)> on_event;
  // Every data datagram from the connected device (points, IMU or malformed), as it came: the
  // recorder writes these bytes, and the tracking pipeline decodes them as replay does.
  // received_ns: CLOCK_REALTIME of its receipt by the kernel (0: not known; use the time now).
  std::function<void(std::span<const std::uint8_t> payload, const Endpoint& from,
                     std::int64_t received_ns)>
      on_datagram;
  // Asked on the data thread after datagrams were handed on: how long the next ones may wait
  // in the socket (detail::DatagramReader::QuietFor). Empty: every datagram is read as it comes.
  std::function<std::chrono::nanoseconds()> quiet_for;
};

class DeviceSession {
 public:
  // `point_buffer`: where point packets are decoded, at least kMaxPointsPerPacket long; empty:
  // a buffer of the session's own. Binds the sockets (throws std::system_error on failure).
  DeviceSession(DeviceSessionConfig config, DeviceSessionCallbacks callbacks,
                std::span<core::Point> point_buffer = {});
  ~DeviceSession();
  DeviceSession(const DeviceSession&) = delete;
  DeviceSession& operator=(const DeviceSession&) = delete;

  // Starts the session's thread. Idempotent.
  void start();
  // Leaves the device (stop sampling, disconnect), stops the thread. Idempotent.
  void stop();

  [[nodiscard]] SessionSnapshot snapshot() const;
  [[nodiscard]] SessionState state() const;

  // Ports the sockets are bound to.
  [[nodiscard]] std::uint16_t broadcast_port() const;
  [[nodiscard]] std::uint16_t cmd_port() const;
  [[nodiscard]] std::uint16_t data_port() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavtrack::driver
