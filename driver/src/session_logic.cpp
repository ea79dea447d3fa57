#include "uavtrack/driver/session_logic.hpp"

#include <cstdio>
#include <utility>

namespace uavtrack::driver {

namespace {

std::string hex_word(std::uint32_t word) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08X", word);
  return text;
}

std::string seconds_text(SteadyClock::duration d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", std::chrono::duration<double>(d).count());
  return text;
}

bool is_return(const core::Point& p) { return p.x != 0.0F || p.y != 0.0F || p.z != 0.0F; }

}  // namespace

std::string_view to_string(SessionState state) {
  switch (state) {
    case SessionState::searching:
      return "searching";
    case SessionState::connecting:
      return "connecting";
    case SessionState::streaming:
      return "streaming";
    case SessionState::lost:
      return "lost";
  }
  return "?";
}

std::string_view to_string(DeviceType type) {
  switch (type) {
    case DeviceType::hub:
      return "Hub";
    case DeviceType::mid40:
      return "Mid-40";
    case DeviceType::tele15:
      return "Tele-15";
    case DeviceType::horizon:
      return "Horizon";
    case DeviceType::mid70:
      return "Mid-70";
    case DeviceType::avia:
      return "Avia";
  }
  return "unknown";
}

std::string_view to_string(LostReason reason) {
  switch (reason) {
    case LostReason::heartbeat_timeout:
      return "no heartbeat ACK";
    case LostReason::data_timeout:
      return "no data";
    case LostReason::command_timeout:
      return "command timed out";
  }
  return "?";
}

std::string_view to_string(SessionEvent::Kind kind) {
  using K = SessionEvent::Kind;
  switch (kind) {
    case K::device_found:
      return "device_found";
    case K::connected:
      return "connected";
    case K::streaming:
      return "streaming";
    case K::lost:
      return "lost";
    case K::reconnected:
      return "reconnected";
    case K::device_restarted:
      return "device_restarted";
    case K::foreign_broadcast:
      return "foreign_broadcast";
    case K::command_failed:
      return "command_failed";
    case K::status_changed:
      return "status_changed";
    case K::abnormal_status:
      return "abnormal_status";
  }
  return "?";
}

SessionLogic::SessionLogic(SessionConfig config) : config_(std::move(config)) {
  if (config_.command_attempts < 1) config_.command_attempts = 1;
}

void SessionLogic::set_host_ports(std::uint16_t data_port, std::uint16_t cmd_port,
                                  std::uint16_t imu_port) {
  host_data_port_ = data_port;
  host_cmd_port_ = cmd_port;
  host_imu_port_ = imu_port;
}

std::uint16_t SessionLogic::next_seq() {
  seq_ = seq_ == 0xFFFF ? 1 : static_cast<std::uint16_t>(seq_ + 1);
  return seq_;
}

template <class M>
std::uint16_t SessionLogic::send(const M& message, DatagramSink& out) {
  std::array<std::uint8_t, kMaxMessageFrame> frame{};
  const std::uint16_t seq = next_seq();
  const auto size = encode_message(frame, seq, message);
  if (size && device_) {
    out.send(device_->command_endpoint, std::span<const std::uint8_t>(frame.data(), *size));
  }
  return seq;
}

void SessionLogic::emit(SessionEvent::Kind kind, std::string text) {
  SessionEvent e;
  e.kind = kind;
  e.state = state_;
  e.status_word = status_word_;
  e.text = std::move(text);
  events_.push_back(std::move(e));
}

std::vector<SessionEvent> SessionLogic::take_events() {
  std::vector<SessionEvent> out;
  out.swap(events_);
  return out;
}

bool SessionLogic::matches(const BroadcastMessage& message, const Endpoint& from) const {
  const std::string& wanted = locked_code_.empty() ? config_.broadcast_code : locked_code_;
  if (!wanted.empty() && message.code() != wanted) return false;
  if (config_.device_ip && from.ip != *config_.device_ip) return false;
  return true;
}

void SessionLogic::on_broadcast_datagram(SteadyTime now, const Endpoint& from,
                                         std::span<const std::uint8_t> datagram,
                                         std::optional<Ipv4> local_ip, DatagramSink& out) {
  on_broadcast_datagram(
      now, from, datagram, [local_ip](const Endpoint&) { return local_ip; }, out);
}

void SessionLogic::on_broadcast_datagram(SteadyTime now, const Endpoint& from,
                                         std::span<const std::uint8_t> datagram,
                                         const LocalAddressOf& local_ip_of, DatagramSink& out) {
  const auto frame = decode_control_frame(datagram);
  if (!frame) return;
  const auto message = decode_as<BroadcastMessage>(*frame);
  if (!message || !matches(*message, from)) return;
  if (from_elsewhere(*message, from)) return;

  switch (state_) {
    case SessionState::searching:
    case SessionState::lost:
      break;
    case SessionState::connecting:
    case SessionState::streaming:
      // A handshake is on its way, or was just acknowledged and this broadcast crossed it.
      if (pending_ && pending_->step == Step::handshake) return;
      if (handshake_done_ && now - handshake_acked_at_ < config_.command_timeout) return;
      if (!recovering_) {
        recovering_ = true;
        lost_at_ = now;
      }
      emit(SessionEvent::Kind::device_restarted,
           "device " + std::string(message->code()) + " broadcasts again: new handshake");
      break;
  }
  begin_handshake(now, *message, from, local_ip_of, out);
}

bool SessionLogic::from_elsewhere(const BroadcastMessage& message, const Endpoint& from) {
  if (!device_ || !handshake_done_ || message.code() != device_->broadcast_code ||
      from == device_->broadcast_source)
    return false;
  // The device itself fell silent past its timeout: it may have come back at a new address.
  if (state_ == SessionState::lost || state_ == SessionState::searching) return false;
  ++stats_.foreign_broadcasts;
  if (!foreign_broadcast_reported_) {
    foreign_broadcast_reported_ = true;
    emit(SessionEvent::Kind::foreign_broadcast,
         "broadcast with the code of device " + device_->broadcast_code + " from " +
             to_string(from) + " ignored: the device answers at " +
             to_string(device_->broadcast_source) + " (further ones are counted, not reported)");
  }
  return true;
}

void SessionLogic::begin_handshake(SteadyTime now, const BroadcastMessage& message,
                                   const Endpoint& from, const LocalAddressOf& local_ip_of,
                                   DatagramSink& out) {
  const std::optional<Ipv4> host = config_.host_ip ? config_.host_ip : local_ip_of(from);
  DeviceInfo info;
  info.broadcast_code = std::string(message.code());
  info.type = message.device_type;
  info.broadcast_source = from;
  info.command_endpoint = {from.ip,
                           config_.device_cmd_port != 0 ? config_.device_cmd_port : from.port};
  info.host_ip = host;
  if (!host) {
    emit(SessionEvent::Kind::command_failed,
         "no host address towards " + to_string(from.ip) + ": cannot handshake");
    return;
  }
  if (device_ && device_->broadcast_code == info.broadcast_code) {
    info.firmware = device_->firmware;
    info.extrinsics = device_->extrinsics;
  }
  device_ = std::move(info);
  if (recovering_) recovery_rehandshake_ = true;
  handshake_done_ = false;
  pending_.reset();
  point_source_port_.reset();
  imu_source_port_.reset();
  foreign_broadcast_reported_ = false;
  state_ = SessionState::connecting;
  emit(SessionEvent::Kind::device_found, std::string(to_string(device_->type)) + " " +
                                             device_->broadcast_code + " at " + to_string(from.ip) +
                                             ": handshaking as " + to_string(*host));
  send_step(now, Step::handshake, 1, out);
}

void SessionLogic::send_step(SteadyTime now, Step step, int attempts, DatagramSink& out) {
  Pending p;
  p.step = step;
  p.sent = now;
  p.attempts = attempts;
  auto record = [&p](auto message, std::uint16_t seq) {
    using M = decltype(message);
    p.seq = seq;
    p.set = M::kSet;
    p.id = M::kId;
  };
  switch (step) {
    case Step::handshake: {
      HandshakeRequest m;
      m.host_ip = device_->host_ip.value_or(Ipv4{});
      m.data_port = host_data_port_;
      m.cmd_port = host_cmd_port_;
      m.imu_port = host_imu_port_;
      record(m, send(m, out));
      break;
    }
    case Step::query_info: {
      const QueryDeviceInfoRequest m;
      record(m, send(m, out));
      break;
    }
    case Step::coordinates: {
      CoordinateSystemRequest m;
      m.system = config_.coordinate_system;
      record(m, send(m, out));
      break;
    }
    case Step::return_mode: {
      SetReturnModeRequest m;
      m.mode = config_.return_mode;
      record(m, send(m, out));
      break;
    }
    case Step::imu_rate: {
      SetImuRateRequest m;
      m.rate = config_.imu ? ImuRate::hz200 : ImuRate::off;
      record(m, send(m, out));
      break;
    }
    case Step::read_extrinsics: {
      const ReadExtrinsicsRequest m;
      record(m, send(m, out));
      break;
    }
    case Step::start_sampling: {
      SamplingRequest m;
      m.start = true;
      record(m, send(m, out));
      break;
    }
    case Step::done:
      return;
  }
  pending_ = p;
}

void SessionLogic::advance(SteadyTime now, Step after, DatagramSink& out) {
  const auto next = static_cast<Step>(static_cast<std::uint8_t>(after) + 1);
  if (next == Step::done) {
    enter_streaming(now);
    return;
  }
  send_step(now, next, 1, out);
}

void SessionLogic::on_command_datagram(SteadyTime now, const Endpoint& from,
                                       std::span<const std::uint8_t> datagram, DatagramSink& out) {
  if (!device_) return;
  // ACKs and pushes come from the device's command socket, which its broadcasts left from.
  if (from.ip != device_->broadcast_source.ip || (from.port != device_->broadcast_source.port &&
                                                  from.port != device_->command_endpoint.port)) {
    ++stats_.foreign_control;
    return;
  }
  const auto frame = decode_control_frame(datagram);
  if (!frame) return;
  if (frame->cmd_type == CmdType::ack) {
    if (frame_is<HeartbeatAck>(*frame)) {
      if (const auto ack = decode_as<HeartbeatAck>(*frame)) on_heartbeat_ack(now, *ack, out);
      return;
    }
    on_ack(now, *frame, out);
    return;
  }
  if (frame->cmd_type == CmdType::msg) {
    if (const auto push = decode_as<AbnormalStatusMessage>(*frame)) {
      ++stats_.abnormal_status_pushes;
      update_status(push->status_code);
      if (last_pushed_word_ != push->status_code) {
        last_pushed_word_ = push->status_code;
        emit(SessionEvent::Kind::abnormal_status,
             "device reports abnormal status " + hex_word(push->status_code));
      }
    }
  }
}

void SessionLogic::on_heartbeat_ack(SteadyTime now, const HeartbeatAck& ack, DatagramSink& out) {
  if (!handshake_done_) return;
  last_heartbeat_ack_ = now;
  work_state_ = ack.work_state;
  if (ack.work_state != WorkState::init) update_status(ack.ack_msg);
  if (state_ == SessionState::lost && !pending_) {
    // The device still counts us as its host: start sampling again.
    state_ = SessionState::connecting;
    send_step(now, Step::start_sampling, 1, out);
  }
}

void SessionLogic::on_ack(SteadyTime now, const FrameView& frame, DatagramSink& out) {
  if (!pending_ || frame.seq != pending_->seq || frame.cmd_set != pending_->set ||
      frame.cmd_id != pending_->id) {
    return;  // late or unknown: its command was already given up
  }
  const Pending p = *pending_;
  pending_.reset();
  const std::uint8_t ret = frame.payload.empty() ? protocol::kRetFail : frame.payload[0];
  switch (p.step) {
    case Step::handshake:
      if (ret != protocol::kRetSuccess) {
        state_ = had_stream_ ? SessionState::lost : SessionState::searching;
        if (!had_stream_) device_.reset();
        emit(SessionEvent::Kind::command_failed, "handshake refused by the device");
        return;
      }
      handshake_done_ = true;
      handshake_acked_at_ = now;
      last_heartbeat_ack_ = now;
      ++stats_.handshakes;
      locked_code_ = device_->broadcast_code;
      emit(SessionEvent::Kind::connected, "handshake acknowledged by " + device_->broadcast_code);
      send_heartbeat(now, out);
      break;
    case Step::query_info:
      if (const auto ack = decode_as<QueryDeviceInfoAck>(frame)) device_->firmware = ack->firmware;
      break;
    case Step::coordinates:
      if (ret != protocol::kRetSuccess) {
        emit(SessionEvent::Kind::command_failed, "coordinate system refused");
      }
      break;
    case Step::return_mode:
      if (ret == protocol::kRetSuccess) {
        return_mode_ = config_.return_mode;
      } else {
        emit(SessionEvent::Kind::command_failed, "return mode refused");
      }
      break;
    case Step::imu_rate:
      if (ret != protocol::kRetSuccess)
        emit(SessionEvent::Kind::command_failed, "IMU rate refused");
      break;
    case Step::read_extrinsics:
      if (const auto ack = decode_as<ReadExtrinsicsAck>(frame);
          ack && ack->ret_code == protocol::kRetSuccess) {
        device_->extrinsics = ack->extrinsics;
      } else {
        emit(SessionEvent::Kind::command_failed, "reading the extrinsics failed");
      }
      break;
    case Step::start_sampling:
      if (ret != protocol::kRetSuccess) {
        if (p.attempts < config_.command_attempts) {
          send_step(now, Step::start_sampling, p.attempts + 1, out);
        } else {
          give_up_setup(now, "start sampling refused");
        }
        return;
      }
      break;
    case Step::done:
      return;
  }
  advance(now, p.step, out);
}

void SessionLogic::send_heartbeat(SteadyTime now, DatagramSink& out) {
  send(HeartbeatRequest{}, out);
  last_heartbeat_sent_ = now;
}

void SessionLogic::enter_streaming(SteadyTime now) {
  state_ = SessionState::streaming;
  last_data_ = now;
  had_stream_ = true;
  emit(SessionEvent::Kind::streaming, "streaming from " + device_->broadcast_code);
  if (recovering_) {
    recovering_ = false;
    ++stats_.reconnects;
    emit(SessionEvent::Kind::reconnected,
         "device " + device_->broadcast_code + " back after " + seconds_text(now - lost_at_) +
             (recovery_rehandshake_ ? " (new handshake)" : " (the device kept the session)"));
  }
}

void SessionLogic::declare_lost(SteadyTime now, LostReason reason) {
  state_ = SessionState::lost;
  pending_.reset();
  ++stats_.losses;
  lost_at_ = now;
  recovering_ = true;
  recovery_rehandshake_ = false;
  SessionEvent e;
  e.kind = SessionEvent::Kind::lost;
  e.state = state_;
  e.reason = reason;
  e.status_word = status_word_;
  e.text = "device " + (device_ ? device_->broadcast_code : std::string("?")) +
           " lost: " + std::string(to_string(reason));
  events_.push_back(std::move(e));
}

void SessionLogic::give_up_setup(SteadyTime now, std::string_view what) {
  pending_.reset();
  emit(SessionEvent::Kind::command_failed, std::string(what));
  if (had_stream_) {
    if (recovering_) {
      state_ = SessionState::lost;
    } else {
      declare_lost(now, LostReason::command_timeout);
    }
  } else {
    state_ = SessionState::searching;
    handshake_done_ = false;
    device_.reset();
  }
}

void SessionLogic::poll(SteadyTime now, DatagramSink& out) {
  if (pending_ && now - pending_->sent >= config_.command_timeout) {
    ++stats_.command_timeouts;
    const Pending p = *pending_;
    pending_.reset();
    if (p.step == Step::handshake) {
      // The next broadcast triggers a new attempt.
      state_ = had_stream_ ? SessionState::lost : SessionState::searching;
      if (!had_stream_) device_.reset();
      emit(SessionEvent::Kind::command_failed, "no handshake ACK");
    } else if (p.attempts < config_.command_attempts) {
      send_step(now, p.step, p.attempts + 1, out);
    } else {
      give_up_setup(now, "setup command timed out");
    }
  }

  if (handshake_done_ && device_ && state_ != SessionState::searching &&
      now - last_heartbeat_sent_ >= config_.heartbeat_period) {
    send_heartbeat(now, out);
  }

  if (state_ == SessionState::streaming) {
    if (now - last_heartbeat_ack_ > config_.heartbeat_timeout) {
      declare_lost(now, LostReason::heartbeat_timeout);
    } else if (now - last_data_ > config_.data_timeout) {
      declare_lost(now, LostReason::data_timeout);
    }
  } else if (state_ == SessionState::connecting && handshake_done_ &&
             now - last_heartbeat_ack_ > config_.heartbeat_timeout) {
    give_up_setup(now, "no heartbeat ACK during setup");
  }

  if (!rate_window_started_) {
    rate_window_started_ = true;
    rate_window_start_ = now;
    rate_packets_ = stats_.point_packets;
    rate_points_ = stats_.points;
    rate_imu_ = stats_.imu_packets;
  } else if (now - rate_window_start_ >= config_.rate_window) {
    const double s = std::chrono::duration<double>(now - rate_window_start_).count();
    stats_.packet_rate_hz = static_cast<double>(stats_.point_packets - rate_packets_) / s;
    stats_.point_rate_hz = static_cast<double>(stats_.points - rate_points_) / s;
    stats_.imu_rate_hz = static_cast<double>(stats_.imu_packets - rate_imu_) / s;
    rate_window_start_ = now;
    rate_packets_ = stats_.point_packets;
    rate_points_ = stats_.points;
    rate_imu_ = stats_.imu_packets;
  }
}

void SessionLogic::shutdown(DatagramSink& out) {
  if (device_ && handshake_done_) {
    SamplingRequest stop;
    stop.start = false;
    send(stop, out);
    send(DisconnectRequest{}, out);
  }
  pending_.reset();
  handshake_done_ = false;
  device_.reset();
  state_ = SessionState::searching;
}

void SessionLogic::update_status(std::uint32_t word) {
  if (status_seen_ && word == status_word_) return;
  status_seen_ = true;
  status_word_ = word;
  emit(SessionEvent::Kind::status_changed, "status word " + hex_word(word));
}

DataResult SessionLogic::on_data_datagram(SteadyTime now, const Endpoint& from,
                                          std::span<const std::uint8_t> datagram,
                                          std::span<core::Point> points) {
  DataResult r;
  r.verdict = DataVerdict::foreign;
  if (!device_) {
    ++stats_.foreign_datagrams;
    ++stats_.foreign_no_device;
    return r;
  }
  if (from.ip != device_->command_endpoint.ip) {
    ++stats_.foreign_datagrams;
    ++stats_.foreign_other_address;
    return r;
  }
  const auto header = decode_packet_header(datagram);
  if (!from_device_data_port(from, header && header->data_type == DataType::imu)) {
    ++stats_.foreign_datagrams;
    ++stats_.foreign_other_port;
    return r;
  }
  r.verdict = DataVerdict::malformed;
  if (!header) {
    ++stats_.malformed_datagrams;
    return r;
  }
  if (header->data_type == DataType::imu) {
    auto imu = decode_imu_packet(datagram);
    if (!imu) {
      ++stats_.malformed_datagrams;
      return r;
    }
    if (!imu_source_port_) imu_source_port_ = from.port;
    ++stats_.imu_packets;
    r.verdict = DataVerdict::imu;
    r.imu = *imu;
    return r;
  }
  auto packet = decode_point_packet(datagram, points);
  if (!packet) {
    ++stats_.malformed_datagrams;
    return r;
  }
  if (!point_source_port_) point_source_port_ = from.port;
  ++stats_.point_packets;
  stats_.points += packet->point_count;
  for (std::size_t i = 0; i < packet->point_count; ++i) {
    if (is_return(points[i])) ++stats_.returns;
  }
  last_data_ = now;
  timestamp_type_ = packet->header.timestamp_type;
  update_status(packet->header.status_code);
  r.verdict = DataVerdict::points;
  r.points = *packet;
  return r;
}

// The device sends each kind of data from one socket: once a packet of that kind has come, only
// that source port is the device's. (Which port a Horizon uses is not documented.)
bool SessionLogic::from_device_data_port(const Endpoint& from, bool imu) const {
  const std::optional<std::uint16_t>& bound = imu ? imu_source_port_ : point_source_port_;
  return !bound || *bound == from.port;
}

SessionSnapshot SessionLogic::snapshot() const {
  SessionSnapshot s;
  s.state = state_;
  s.device = device_;
  s.work_state = work_state_;
  s.status_word = status_word_;
  s.status = decode_status_code(status_word_);
  s.timestamp_type = timestamp_type_;
  s.return_mode = return_mode_;
  s.stats = stats_;
  return s;
}

}  // namespace uavtrack::driver
