// SessionLogic against a fake clock and a scripted device: no sockets.
#include <algorithm>
#include <catch2/catch.hpp>

#include "protocol_test_support.hpp"
#include "uavtrack/driver/session_logic.hpp"

using namespace uavtrack::driver;
using namespace uavtrack::driver::test;
using namespace std::chrono_literals;
using Kind = SessionEvent::Kind;

namespace {

const SteadyTime kT0 = SteadyTime{} + 1000s;
constexpr Ipv4 kDeviceIp{127, 0, 0, 2};
constexpr Ipv4 kHostIp{127, 0, 0, 1};
constexpr Ipv4 kOtherIp{127, 0, 0, 3};
const Endpoint kDeviceCmd{kDeviceIp, 65000};
constexpr std::string_view kCode = "0TFDG3U99101431";

struct Harness {
  explicit Harness(SessionConfig config = {}) : logic(std::move(config)) {
    logic.set_host_ports(56001, 55501, 56002);
  }

  void collect() {
    for (auto& e : logic.take_events()) events.push_back(std::move(e));
  }
  [[nodiscard]] std::size_t count(Kind k) const {
    return static_cast<std::size_t>(
        std::count_if(events.begin(), events.end(), [k](const auto& e) { return e.kind == k; }));
  }

  void broadcast(std::string_view code = kCode, Ipv4 from = kDeviceIp) {
    logic.on_broadcast_datagram(now, {from, 65000}, broadcast_frame(code), kHostIp, sink);
    collect();
  }
  std::vector<Sent> sent() {
    std::vector<Sent> out;
    for (const auto& d : sink.take()) out.push_back(decode_sent(d));
    return out;
  }
  void reply(const std::vector<std::uint8_t>& frame) {
    logic.on_command_datagram(now, kDeviceCmd, frame, sink);
    collect();
  }
  // Acknowledges everything sent until nothing more is; returns what was sent.
  std::vector<Sent> answer_all(std::uint32_t status = 0) {
    std::vector<Sent> all;
    for (auto batch = sent(); !batch.empty(); batch = sent()) {
      for (const auto& s : batch) {
        all.push_back(s);
        if (const auto ack = ack_for(s, status)) reply(*ack);
      }
    }
    return all;
  }
  void poll() {
    logic.poll(now, sink);
    collect();
  }
  // Advances the clock in 50 ms steps, polling at each.
  void run_for(SteadyClock::duration d) {
    const SteadyTime end = now + d;
    while (now < end) {
      now += 50ms;
      poll();
    }
  }
  void connect() {
    broadcast();
    answer_all();
    REQUIRE(logic.state() == SessionState::streaming);
  }
  DataResult data(const std::vector<std::uint8_t>& bytes, Ipv4 from = kDeviceIp,
                  std::uint16_t port = 40000) {
    auto r = logic.on_data_datagram(now, {from, port}, bytes, points);
    collect();
    return r;
  }

  SessionLogic logic;
  RecordingSink sink;
  SteadyTime now = kT0;
  std::array<uavtrack::core::Point, kMaxPointsPerPacket> points{};
  std::vector<SessionEvent> events;
};

}  // namespace

TEST_CASE("session answers only the broadcast its filter names", "[driver][session]") {
  SessionConfig config;
  config.broadcast_code = std::string(kCode);
  config.device_ip = kDeviceIp;
  Harness h(config);

  h.broadcast("OTHERDEVICE0001");
  h.broadcast(kCode, kOtherIp);
  CHECK(h.sink.sent.empty());
  CHECK(h.logic.state() == SessionState::searching);

  h.broadcast(kCode);
  const auto sent = h.sent();
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].to == kDeviceCmd);
  REQUIRE(holds<HandshakeRequest>(sent[0]));
  const auto& hs = std::get<HandshakeRequest>(sent[0].message);
  CHECK(hs.host_ip == kHostIp);
  CHECK(hs.data_port == 56001);
  CHECK(hs.cmd_port == 55501);
  CHECK(hs.imu_port == 56002);
  CHECK(h.logic.state() == SessionState::connecting);
  CHECK(h.count(Kind::device_found) == 1);
}

TEST_CASE("session sends commands to the broadcast's source port when told to",
          "[driver][session]") {
  SessionConfig config;
  config.device_cmd_port = 0;
  config.host_ip = Ipv4{10, 0, 0, 1};
  Harness h(config);
  h.logic.on_broadcast_datagram(h.now, {kDeviceIp, 40123}, broadcast_frame(kCode), kHostIp, h.sink);
  const auto sent = h.sent();
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].to == Endpoint{kDeviceIp, 40123});
  CHECK(std::get<HandshakeRequest>(sent[0].message).host_ip == Ipv4{10, 0, 0, 1});
}

TEST_CASE("session sets the device up in the protocol's order", "[driver][session]") {
  SessionConfig config;
  config.return_mode = ReturnMode::dual;
  Harness h(config);
  h.broadcast();
  const auto sent = h.answer_all();

  std::vector<std::string> order;
  for (const auto& s : sent) {
    order.push_back(std::visit(
        [](const auto& m) -> std::string {
          using M = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<M, HandshakeRequest>) return "handshake";
          if constexpr (std::is_same_v<M, QueryDeviceInfoRequest>) return "info";
          if constexpr (std::is_same_v<M, HeartbeatRequest>) return "heartbeat";
          if constexpr (std::is_same_v<M, CoordinateSystemRequest>) return "coordinates";
          if constexpr (std::is_same_v<M, SetReturnModeRequest>) return "return mode";
          if constexpr (std::is_same_v<M, SetImuRateRequest>) return "imu";
          if constexpr (std::is_same_v<M, ReadExtrinsicsRequest>) return "extrinsics";
          if constexpr (std::is_same_v<M, SamplingRequest>) return m.start ? "start" : "stop";
          return "other";
        },
        s.message));
  }
  CHECK(order == std::vector<std::string>{"handshake", "heartbeat", "info", "coordinates",
                                          "return mode", "imu", "extrinsics", "start"});
  for (const auto& s : sent) {
    if (holds<SetReturnModeRequest>(s)) {
      CHECK(std::get<SetReturnModeRequest>(s.message).mode == ReturnMode::dual);
    }
    if (holds<SetImuRateRequest>(s)) {
      CHECK(std::get<SetImuRateRequest>(s.message).rate == ImuRate::hz200);
    }
  }
  // Sequence numbers are all different.
  for (std::size_t i = 1; i < sent.size(); ++i) CHECK(sent[i].seq != sent[i - 1].seq);

  const auto snap = h.logic.snapshot();
  CHECK(snap.state == SessionState::streaming);
  REQUIRE(snap.device.has_value());
  CHECK(snap.device->broadcast_code == kCode);
  CHECK(snap.device->firmware == std::array<std::uint8_t, 4>{6, 10, 0, 0});
  REQUIRE(snap.device->extrinsics.has_value());
  CHECK(*snap.device->extrinsics == test_extrinsics());
  CHECK(snap.return_mode == ReturnMode::dual);
  CHECK(snap.stats.handshakes == 1);
  CHECK(h.count(Kind::connected) == 1);
  CHECK(h.count(Kind::streaming) == 1);
  CHECK(h.count(Kind::reconnected) == 0);
}

TEST_CASE("session heartbeats every 800 ms", "[driver][session]") {
  Harness h;
  h.connect();
  int heartbeats = 0;
  for (int i = 0; i < 80; ++i) {  // 4 s
    h.now += 50ms;
    h.data(point_packet(i * 1'000'000));
    h.poll();
    for (const auto& s : h.answer_all()) heartbeats += holds<HeartbeatRequest>(s) ? 1 : 0;
  }
  CHECK(heartbeats == 5);  // at 0.8, 1.6, 2.4, 3.2, 4.0 s
  CHECK(h.logic.state() == SessionState::streaming);
}

TEST_CASE("session retries a setup command, then gives up", "[driver][session]") {
  SessionConfig config;
  config.command_attempts = 3;
  Harness h(config);
  h.broadcast();
  auto sent = h.sent();
  REQUIRE(sent.size() == 1);
  h.reply(*ack_for(sent[0]));  // handshake acknowledged
  sent = h.sent();             // heartbeat + query info, left unanswered
  REQUIRE(sent.size() == 2);
  std::vector<std::uint16_t> seqs{sent[1].seq};
  for (int attempt = 2; attempt <= 3; ++attempt) {
    h.now += 500ms;
    h.poll();
    const auto again = h.sent();
    const auto query = std::find_if(again.begin(), again.end(), holds<QueryDeviceInfoRequest>);
    REQUIRE(query != again.end());
    seqs.push_back(query->seq);
  }
  CHECK(seqs[0] != seqs[1]);
  CHECK(seqs[1] != seqs[2]);
  // A late ACK of the first attempt is not taken for the last one.
  h.reply(frame_of(QueryDeviceInfoAck{0, {1, 2, 3, 4}}, seqs[0]));
  CHECK(h.logic.state() == SessionState::connecting);
  h.now += 500ms;
  h.poll();
  CHECK(h.logic.state() == SessionState::searching);
  CHECK(h.count(Kind::command_failed) == 1);
  CHECK(h.logic.stats().command_timeouts == 3);
}

TEST_CASE("session without a handshake ACK waits for the next broadcast", "[driver][session]") {
  Harness h;
  h.broadcast();
  h.sink.take();
  h.broadcast();  // a handshake is on its way: no second one
  CHECK(h.sink.sent.empty());
  h.now += 500ms;
  h.poll();
  CHECK(h.logic.state() == SessionState::searching);
  h.broadcast();
  h.answer_all();
  CHECK(h.logic.state() == SessionState::streaming);
}

TEST_CASE("session declares the device lost without heartbeat ACKs and gets it back",
          "[driver][session]") {
  SessionConfig config;
  config.heartbeat_timeout = 300ms;
  config.data_timeout = 10s;
  Harness h(config);
  h.connect();
  // The device falls silent: heartbeats go unanswered.
  h.run_for(400ms);
  h.sink.take();
  CHECK(h.logic.state() == SessionState::lost);
  REQUIRE(h.count(Kind::lost) == 1);
  const auto lost = *std::find_if(h.events.begin(), h.events.end(),
                                  [](const auto& e) { return e.kind == Kind::lost; });
  CHECK(lost.reason == LostReason::heartbeat_timeout);
  CHECK(h.logic.stats().losses == 1);

  // Heartbeats continue while lost; the device answers one again: sampling restarts.
  h.run_for(1s);
  const auto sent = h.answer_all();
  CHECK(std::any_of(sent.begin(), sent.end(), holds<HeartbeatRequest>));
  CHECK(std::any_of(sent.begin(), sent.end(), holds<SamplingRequest>));
  CHECK_FALSE(std::any_of(sent.begin(), sent.end(), holds<HandshakeRequest>));
  CHECK(h.logic.state() == SessionState::streaming);
  CHECK(h.count(Kind::reconnected) == 1);
  CHECK(h.events.back().text.find("kept the session") != std::string::npos);
  CHECK(h.logic.stats().reconnects == 1);
}

TEST_CASE("session declares the device lost when data stops", "[driver][session]") {
  SessionConfig config;
  config.data_timeout = 300ms;
  Harness h(config);
  h.connect();
  h.data(point_packet(0));
  for (int i = 0; i < 10; ++i) {
    h.now += 50ms;
    h.poll();
    h.answer_all();  // heartbeats still answered
  }
  CHECK(h.logic.state() == SessionState::lost);
  CHECK(h.events.back().reason == LostReason::data_timeout);
}

TEST_CASE("a broadcast from the connected device means a new handshake", "[driver][session]") {
  Harness h;
  h.connect();
  h.data(point_packet(5'000'000'000));
  h.run_for(1s);
  h.answer_all();
  h.broadcast();  // the device restarted
  CHECK(h.count(Kind::device_restarted) == 1);
  CHECK(h.logic.state() == SessionState::connecting);
  const auto sent = h.answer_all();
  REQUIRE(!sent.empty());
  CHECK(holds<HandshakeRequest>(sent.front()));
  CHECK(h.logic.state() == SessionState::streaming);
  CHECK(h.logic.stats().handshakes == 2);
  CHECK(h.count(Kind::reconnected) == 1);
  CHECK(h.events.back().text.find("new handshake") != std::string::npos);
}

TEST_CASE("a lost device that broadcasts again is handshaken again", "[driver][session]") {
  SessionConfig config;
  config.heartbeat_timeout = 300ms;
  Harness h(config);
  h.connect();
  h.run_for(2s);  // no answers: lost
  CHECK(h.logic.state() == SessionState::lost);
  h.sink.take();
  h.broadcast("ANOTHERDEVICE01");  // stays with its own device
  CHECK(h.sink.sent.empty());
  h.broadcast();
  h.answer_all();
  CHECK(h.logic.state() == SessionState::streaming);
  CHECK(h.logic.stats().reconnects == 1);
}

TEST_CASE("session accepts data only from its device", "[driver][session]") {
  Harness h;
  CHECK(h.data(point_packet(0)).verdict == DataVerdict::foreign);  // no device yet
  h.connect();
  CHECK(h.data(point_packet(0), kOtherIp).verdict == DataVerdict::foreign);
  const auto r = h.data(point_packet(400'000));
  REQUIRE(r.verdict == DataVerdict::points);
  CHECK(r.points.point_count == 96);
  CHECK(h.points[0].x == Approx(1.0F));
  CHECK(h.points[95].x == Approx(96.0F));
  CHECK(h.points[1].t_ns == 400'000 + 4'167);
  CHECK(h.data(imu_packet(0)).verdict == DataVerdict::imu);
  std::vector<std::uint8_t> bad = point_packet(800'000);
  bad[0] = 4;  // wrong version
  CHECK(h.data(bad).verdict == DataVerdict::malformed);
  bad.resize(30);
  bad[0] = 5;
  CHECK(h.data(bad).verdict == DataVerdict::malformed);

  const auto& stats = h.logic.stats();
  CHECK(stats.foreign_datagrams == 2);
  CHECK(stats.malformed_datagrams == 2);
  CHECK(stats.point_packets == 1);
  CHECK(stats.imu_packets == 1);
  CHECK(stats.points == 96);
  CHECK(stats.returns == 96);
}

TEST_CASE("session takes each kind of data from one source port of the device",
          "[driver][session]") {
  Harness h;
  h.connect();
  CHECK(h.data(point_packet(0), kDeviceIp, 40000).verdict == DataVerdict::points);
  CHECK(h.data(point_packet(400'000), kDeviceIp, 40001).verdict == DataVerdict::foreign);
  CHECK(h.data(imu_packet(0), kDeviceIp, 40002).verdict == DataVerdict::imu);
  CHECK(h.data(imu_packet(5'000'000), kDeviceIp, 40000).verdict == DataVerdict::foreign);
  CHECK(h.data(point_packet(400'000), kDeviceIp, 40000).verdict == DataVerdict::points);
  CHECK(h.data(point_packet(800'000), kOtherIp, 40000).verdict == DataVerdict::foreign);
  const auto& stats = h.logic.stats();
  CHECK(stats.foreign_other_port == 2);
  CHECK(stats.foreign_other_address == 1);
  CHECK(stats.foreign_no_device == 0);
  CHECK(stats.foreign_datagrams == 3);
  CHECK(stats.point_packets == 2);
}

TEST_CASE("a broadcast with the device's code from elsewhere is ignored while it streams",
          "[driver][session]") {
  Harness h;
  h.connect();
  h.data(point_packet(0));
  h.sink.take();
  for (int i = 0; i < 5; ++i) h.broadcast(kCode, kOtherIp);
  // The device's own address, but not the port its broadcasts and ACKs come from.
  h.logic.on_broadcast_datagram(h.now, {kDeviceIp, 65001}, broadcast_frame(kCode), kHostIp, h.sink);
  h.collect();
  CHECK(h.sink.sent.empty());
  CHECK(h.logic.state() == SessionState::streaming);
  CHECK(h.logic.stats().foreign_broadcasts == 6);
  CHECK(h.logic.stats().handshakes == 1);
  CHECK(h.count(Kind::foreign_broadcast) == 1);  // reported once
  CHECK(h.count(Kind::device_restarted) == 0);
  REQUIRE(h.logic.snapshot().device.has_value());
  CHECK(h.logic.snapshot().device->command_endpoint == kDeviceCmd);
  // Its data still flows.
  CHECK(h.data(point_packet(400'000)).verdict == DataVerdict::points);
}

TEST_CASE("a broadcast with the device's code from elsewhere is taken once the device is lost",
          "[driver][session]") {
  SessionConfig config;
  config.heartbeat_timeout = 300ms;
  Harness h(config);
  h.connect();
  h.run_for(400ms);  // no heartbeat answers
  REQUIRE(h.logic.state() == SessionState::lost);
  h.sink.take();
  h.broadcast(kCode, kOtherIp);
  const auto sent = h.sent();
  REQUIRE(sent.size() == 1);
  CHECK(holds<HandshakeRequest>(sent[0]));
  CHECK(sent[0].to == Endpoint{kOtherIp, 65000});
  CHECK(h.logic.stats().foreign_broadcasts == 0);
}

TEST_CASE("session takes ACKs only from the device's command endpoint", "[driver][session]") {
  Harness h;
  h.broadcast();
  const auto sent = h.sent();
  REQUIRE(sent.size() == 1);
  const auto ack = ack_for(sent[0]);
  REQUIRE(ack.has_value());
  h.logic.on_command_datagram(h.now, {kOtherIp, 65000}, *ack, h.sink);
  h.logic.on_command_datagram(h.now, {kDeviceIp, 65001}, *ack, h.sink);
  CHECK(h.logic.stats().handshakes == 0);
  CHECK(h.logic.stats().foreign_control == 2);
  h.reply(*ack);
  CHECK(h.logic.stats().handshakes == 1);
}

TEST_CASE("session asks for the local address only when a handshake begins", "[driver][session]") {
  Harness h;
  int asked = 0;
  const SessionLogic::LocalAddressOf local = [&asked](const Endpoint&) {
    ++asked;
    return std::optional<Ipv4>(kHostIp);
  };
  const auto other = broadcast_frame("OTHERDEVICE0001");
  const std::vector<std::uint8_t> noise(34, 0xA5);
  for (int i = 0; i < 1000; ++i) {
    h.logic.on_broadcast_datagram(h.now, {kOtherIp, 65000}, noise, local, h.sink);
    h.logic.on_broadcast_datagram(h.now, {kOtherIp, 65000}, other, local, h.sink);
  }
  CHECK(asked == 1);  // the first device heard: a handshake
  for (int i = 0; i < 1000; ++i)
    h.logic.on_broadcast_datagram(h.now, {kOtherIp, 65000}, other, local, h.sink);
  CHECK(asked == 1);  // its handshake is on its way
}

TEST_CASE("session exposes the status bits and the time sync in use", "[driver][session]") {
  Harness h;
  h.broadcast();
  constexpr std::uint32_t kPtpOk = (1U << 13) | (1U << 14);  // ptp_status, time sync PTP
  h.answer_all(kPtpOk);
  auto snap = h.logic.snapshot();
  CHECK(snap.work_state == WorkState::normal);
  CHECK(snap.status_word == kPtpOk);
  CHECK(snap.status.ptp_status);
  CHECK(snap.status.time_sync_status == TimeSyncStatus::ptp);
  CHECK_FALSE(snap.timestamp_type.has_value());

  h.data(point_packet(123'000'000'000, TimestampType::ptp, kPtpOk));
  snap = h.logic.snapshot();
  CHECK(snap.timestamp_type == TimestampType::ptp);

  constexpr std::uint32_t kMotorError = 2U << 4;
  h.reply(frame_of(AbnormalStatusMessage{kMotorError}));
  h.reply(frame_of(AbnormalStatusMessage{kMotorError}));
  snap = h.logic.snapshot();
  CHECK(snap.status.motor_status == 2);
  CHECK(snap.stats.abnormal_status_pushes == 2);
  CHECK(h.count(Kind::abnormal_status) == 1);  // reported once per new word
  CHECK(h.count(Kind::status_changed) == 2);
}

TEST_CASE("session measures packet and point rates", "[driver][session]") {
  Harness h;
  h.connect();
  h.poll();  // opens the rate window
  const SteadyTime start = h.now;
  for (int k = 0; k < 2500; ++k) {
    h.now = start + std::chrono::microseconds(400 * k);
    h.data(point_packet(k * 400'000));
    if (k % 100 == 0) h.answer_all();
  }
  h.now = start + 1s;
  h.poll();
  const auto& stats = h.logic.stats();
  CHECK(stats.packet_rate_hz == Approx(2500.0));
  CHECK(stats.point_rate_hz == Approx(240000.0));
}

TEST_CASE("session leaves the device on shutdown", "[driver][session]") {
  Harness h;
  h.connect();
  h.logic.shutdown(h.sink);
  const auto sent = h.sent();
  REQUIRE(sent.size() == 2);
  REQUIRE(holds<SamplingRequest>(sent[0]));
  CHECK_FALSE(std::get<SamplingRequest>(sent[0].message).start);
  CHECK(holds<DisconnectRequest>(sent[1]));
  CHECK(h.logic.state() == SessionState::searching);
}

TEST_CASE("a refused handshake leaves the session searching", "[driver][session]") {
  Harness h;
  h.broadcast();
  const auto sent = h.sent();
  REQUIRE(sent.size() == 1);
  h.reply(frame_of(HandshakeAck{protocol::kRetFail}, sent[0].seq));
  CHECK(h.logic.state() == SessionState::searching);
  CHECK(h.count(Kind::command_failed) == 1);
  CHECK(h.data(point_packet(0)).verdict == DataVerdict::foreign);
  h.broadcast();  // tries again
  CHECK(h.logic.state() == SessionState::connecting);
}
