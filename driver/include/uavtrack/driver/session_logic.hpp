#pragma once
// The host side of the Livox SDK v1 control protocol for one device, without sockets or clocks.
//
// SessionLogic is fed datagrams and the current time; it writes the datagrams it wants sent to a
// DatagramSink and queues events for its owner. It decides which broadcast to answer, what to
// send next during setup, when to heartbeat, when a command or the device has timed out, and
// which data datagrams to accept. DeviceSession (device_session.hpp) wraps it with sockets.
//
// States: searching (no device yet) -> connecting (handshake and setup commands) -> streaming
// (sampling, heartbeats acknowledged, data flowing) -> lost (no heartbeat ACK or no data for the
// configured time). From lost it gets the device back by itself: a heartbeat ACK means the
// device still counts us as its host (sampling is started again); a broadcast means it has
// dropped us or restarted (a new handshake). A broadcast from the device while streaming also
// means it restarted, and leads to a new handshake.
//
// Once connected, the session is bound to the device's endpoints: ACKs and pushes only from its
// command port or the broadcast's source, data only from the device's address and, per kind
// (points, IMU), the source port of the first data packet. A broadcast with the device's code from
// anywhere else is counted and reported once, and taken only when the device itself has gone silent
// (lost).

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/commands.hpp"
#include "uavtrack/driver/data_packet.hpp"
#include "uavtrack/driver/endpoint.hpp"
#include "uavtrack/driver/status_code.hpp"

namespace uavtrack::driver {

using SteadyClock = std::chrono::steady_clock;
using SteadyTime = SteadyClock::time_point;
using Millis = std::chrono::milliseconds;

enum class SessionState : std::uint8_t { searching, connecting, streaming, lost };
std::string_view to_string(SessionState state);
std::string_view to_string(DeviceType type);

struct SessionConfig {
  // Connect only to the device with this broadcast code; empty: the first device heard. After
  // the first connection the session stays with that device's code.
  std::string broadcast_code;
  // Connect only to a device at this address.
  std::optional<Ipv4> device_ip;
  // Host address announced in the handshake; empty: the local address the host uses towards
  // the device (given with each broadcast by the socket layer).
  std::optional<Ipv4> host_ip;
  // Device port for commands; 0: the source port of the device's broadcast.
  std::uint16_t device_cmd_port = protocol::kDeviceCmdPort;

  CoordinateSystem coordinate_system = CoordinateSystem::cartesian;
  ReturnMode return_mode = ReturnMode::first;
  bool imu = true;  // ask for IMU packets at 200 Hz

  Millis command_timeout{500};     // ACK wait for each command (protocol: 500 ms)
  int command_attempts = 3;        // sends of one setup command before giving up
  Millis heartbeat_period{800};    // protocol: sent when more than 800 ms have passed
  Millis heartbeat_timeout{3000};  // no heartbeat ACK this long: lost (protocol: 3 s)
  Millis data_timeout{1000};       // streaming and no data this long: lost
  Millis rate_window{1000};        // packet and point rates are averaged over this window
};

// What the session knows about the device it talks to.
struct DeviceInfo {
  std::string broadcast_code;
  DeviceType type = DeviceType::horizon;
  Endpoint broadcast_source;               // where its broadcasts, ACKs and pushes come from
  Endpoint command_endpoint;               // where commands go
  std::optional<Ipv4> host_ip;             // what the handshake announced
  std::array<std::uint8_t, 4> firmware{};  // AA.BB.CC.DD once queried
  std::optional<Extrinsics> extrinsics;    // once read
};

enum class LostReason : std::uint8_t { heartbeat_timeout, data_timeout, command_timeout };
std::string_view to_string(LostReason reason);

struct SessionEvent {
  enum class Kind : std::uint8_t {
    device_found,       // a matching broadcast: handshaking
    connected,          // handshake acknowledged
    streaming,          // setup done, sampling started
    lost,               // device lost (see reason)
    reconnected,        // streaming again after a loss (text says how)
    device_restarted,   // the connected device broadcast again: it restarted or dropped us
    foreign_broadcast,  // the first broadcast with the device's code from elsewhere: ignored
    command_failed,     // a setup command was refused or timed out (text says which)
    status_changed,     // the status word changed
    abnormal_status,    // the device pushed an abnormal-status message
  };
  Kind kind = Kind::device_found;
  SessionState state = SessionState::searching;  // state after the event
  std::optional<LostReason> reason;              // for lost
  std::uint32_t status_word = 0;                 // for status_changed, abnormal_status
  std::string text;                              // one line for people
};
std::string_view to_string(SessionEvent::Kind kind);

struct SessionStats {
  std::uint64_t point_packets = 0;
  std::uint64_t imu_packets = 0;
  std::uint64_t points = 0;   // decoded point slots, empty ones included
  std::uint64_t returns = 0;  // points that are not (0, 0, 0)
  // Data not from the connected device, dropped: foreign_no_device + foreign_other_address +
  // foreign_other_port.
  std::uint64_t foreign_datagrams = 0;
  std::uint64_t foreign_no_device = 0;      // no device connected yet
  std::uint64_t foreign_other_address = 0;  // from another address than the device's
  std::uint64_t foreign_other_port = 0;     // from the device's address, another source port
  std::uint64_t foreign_control = 0;        // on the command port, not from the device's endpoint
  std::uint64_t foreign_broadcasts = 0;     // the device's code from elsewhere while it is alive
  std::uint64_t malformed_datagrams = 0;    // from the device, but not decodable: dropped
  std::uint64_t handshakes = 0;             // acknowledged handshakes
  std::uint64_t losses = 0;
  std::uint64_t reconnects = 0;
  std::uint64_t command_timeouts = 0;
  std::uint64_t abnormal_status_pushes = 0;
  double packet_rate_hz = 0.0;  // point packets per second over the last rate window
  double point_rate_hz = 0.0;   // point slots per second over the last rate window
  double imu_rate_hz = 0.0;
};

struct SessionSnapshot {
  SessionState state = SessionState::searching;
  std::optional<DeviceInfo> device;
  std::optional<WorkState> work_state;  // from the last heartbeat ACK
  std::uint32_t status_word = 0;        // last seen in a heartbeat ACK, push or data packet
  StatusCode status;                    // status_word decoded
  // Timestamp type of the last data packet: the time sync in use as the data says it.
  std::optional<TimestampType> timestamp_type;
  std::optional<ReturnMode> return_mode;  // as acknowledged by the device
  SessionStats stats;
};

// What on_data did with a datagram.
enum class DataVerdict : std::uint8_t { points, imu, foreign, malformed };

struct DataResult {
  DataVerdict verdict = DataVerdict::foreign;
  PointPacket points;  // verdict points: the points are in the caller's span
  ImuPacket imu;       // verdict imu
};

class SessionLogic {
 public:
  explicit SessionLogic(SessionConfig config);

  // The host ports announced in the handshake: the ports the sockets are bound to. IMU packets
  // may share the data port; they are told apart by data type.
  void set_host_ports(std::uint16_t data_port, std::uint16_t cmd_port, std::uint16_t imu_port);

  // The host's address towards a device, asked for only when a handshake begins (finding it may
  // cost a socket: not something to do for every datagram a stranger sends).
  using LocalAddressOf = std::function<std::optional<Ipv4>(const Endpoint& device)>;
  // A datagram on the broadcast port.
  void on_broadcast_datagram(SteadyTime now, const Endpoint& from,
                             std::span<const std::uint8_t> datagram,
                             const LocalAddressOf& local_ip_of, DatagramSink& out);
  // The same with the local address known beforehand.
  void on_broadcast_datagram(SteadyTime now, const Endpoint& from,
                             std::span<const std::uint8_t> datagram, std::optional<Ipv4> local_ip,
                             DatagramSink& out);
  // A datagram on the command port (ACKs and pushed messages).
  void on_command_datagram(SteadyTime now, const Endpoint& from,
                           std::span<const std::uint8_t> datagram, DatagramSink& out);
  // A datagram on the data port. Point packets are decoded into `points` (kMaxPointsPerPacket
  // always fits); nothing is allocated.
  DataResult on_data_datagram(SteadyTime now, const Endpoint& from,
                              std::span<const std::uint8_t> datagram,
                              std::span<core::Point> points);
  // Timers: command timeouts, heartbeats, loss detection, rates. Call at least every 50 ms.
  void poll(SteadyTime now, DatagramSink& out);
  // Leaves the device: stop sampling and disconnect (no ACK awaited), back to searching.
  void shutdown(DatagramSink& out);

  [[nodiscard]] SessionState state() const { return state_; }
  [[nodiscard]] SessionSnapshot snapshot() const;
  [[nodiscard]] const SessionStats& stats() const { return stats_; }
  // Events since the last call, oldest first.
  std::vector<SessionEvent> take_events();
  [[nodiscard]] bool has_events() const { return !events_.empty(); }

 private:
  enum class Step : std::uint8_t {
    handshake,
    query_info,
    coordinates,
    return_mode,
    imu_rate,
    read_extrinsics,
    start_sampling,
    done,
  };
  struct Pending {
    Step step = Step::handshake;
    std::uint16_t seq = 0;
    std::uint8_t set = 0;
    std::uint8_t id = 0;
    SteadyTime sent{};
    int attempts = 0;
  };

  bool matches(const BroadcastMessage& message, const Endpoint& from) const;
  void begin_handshake(SteadyTime now, const BroadcastMessage& message, const Endpoint& from,
                       const LocalAddressOf& local_ip_of, DatagramSink& out);
  bool from_elsewhere(const BroadcastMessage& message, const Endpoint& from);
  void send_step(SteadyTime now, Step step, int attempts, DatagramSink& out);
  void advance(SteadyTime now, Step after, DatagramSink& out);
  void on_ack(SteadyTime now, const FrameView& frame, DatagramSink& out);
  void on_heartbeat_ack(SteadyTime now, const HeartbeatAck& ack, DatagramSink& out);
  void send_heartbeat(SteadyTime now, DatagramSink& out);
  void enter_streaming(SteadyTime now);
  void declare_lost(SteadyTime now, LostReason reason);
  void give_up_setup(SteadyTime now, std::string_view what);
  void update_status(std::uint32_t word);
  bool from_device_data_port(const Endpoint& from, bool imu) const;
  template <class M>
  std::uint16_t send(const M& message, DatagramSink& out);
  void emit(SessionEvent::Kind kind, std::string text);
  std::uint16_t next_seq();

  SessionConfig config_;
  std::uint16_t host_data_port_ = protocol::kHostDataPort;
  std::uint16_t host_cmd_port_ = protocol::kHostCmdPort;
  std::uint16_t host_imu_port_ = protocol::kHostDataPort;

  SessionState state_ = SessionState::searching;
  std::optional<DeviceInfo> device_;
  std::string locked_code_;  // the device we stay with after the first connection
  bool had_stream_ = false;  // streamed at least once: failures fall back to lost
  bool recovering_ = false;  // working back from lost: the next streaming is a reconnection
  bool recovery_rehandshake_ = false;
  SteadyTime lost_at_{};
  std::optional<Pending> pending_;
  bool handshake_done_ = false;
  SteadyTime handshake_acked_at_{};
  SteadyTime last_heartbeat_sent_{};
  SteadyTime last_heartbeat_ack_{};
  SteadyTime last_data_{};
  std::uint16_t seq_ = 0;

  std::optional<WorkState> work_state_;
  std::uint32_t status_word_ = 0;
  bool status_seen_ = false;
  std::optional<TimestampType> timestamp_type_;
  std::optional<ReturnMode> return_mode_;

  // Source ports of the device's point and IMU data, bound at the first packet of each.
  std::optional<std::uint16_t> point_source_port_;
  std::optional<std::uint16_t> imu_source_port_;
  bool foreign_broadcast_reported_ = false;  // since the last handshake
  std::optional<std::uint32_t> last_pushed_word_;

  SessionStats stats_;
  SteadyTime rate_window_start_{};
  bool rate_window_started_ = false;
  std::uint64_t rate_packets_ = 0;
  std::uint64_t rate_points_ = 0;
  std::uint64_t rate_imu_ = 0;

  std::vector<SessionEvent> events_;
};

}  // namespace uavtrack::driver
