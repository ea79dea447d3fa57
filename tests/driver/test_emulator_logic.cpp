// EmulatorLogic and its parts against a fake clock: no sockets.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "protocol_test_support.hpp"
#include "uavtrack/driver/emulator/demo_scene.hpp"
#include "uavtrack/driver/emulator/emulator_logic.hpp"
#include "uavtrack/driver/emulator/fault_injector.hpp"
#include "uavtrack/driver/emulator/packet_feed.hpp"

using namespace uavtrack::driver;
using namespace uavtrack::driver::emulator;
using namespace uavtrack::driver::test;
using namespace std::chrono_literals;
using uavtrack::core::Point;

namespace {

const SteadyTime kT0 = SteadyTime{} + 500s;
constexpr Ipv4 kHostIp{127, 0, 0, 1};
const Endpoint kHostCmd{kHostIp, 55501};
const Endpoint kBroadcastTo{{127, 0, 0, 9}, 45000};

EmulatorConfig test_config() {
  EmulatorConfig c;
  c.broadcast_to = kBroadcastTo;
  c.broadcast_interval = 100ms;
  c.host_timeout = 300ms;
  c.reboot_duration = 200ms;
  return c;
}

struct Device {
  explicit Device(EmulatorConfig config = test_config(),
                  std::shared_ptr<QueuedPointFeed> points = std::make_shared<QueuedPointFeed>())
      : queue(std::move(points)),
        logic(std::move(config), std::make_shared<PointPacketFeed>(queue), kT0) {}

  template <class M>
  Sent command(const M& m, Endpoint from = kHostCmd) {
    logic.on_command_datagram(now, from, frame_of(m, ++seq), control);
    auto sent = control.take();
    REQUIRE(sent.size() == 1);
    auto s = decode_sent(sent[0]);
    CHECK(s.to == from);
    CHECK(s.seq == seq);
    return s;
  }
  void handshake(bool separate_imu_port = true) {
    HandshakeRequest hs;
    hs.host_ip = kHostIp;
    hs.data_port = 56001;
    hs.cmd_port = kHostCmd.port;
    hs.imu_port = separate_imu_port ? 56002 : 56001;
    const auto ack = command(hs);
    REQUIRE(holds<HandshakeAck>(ack));
    CHECK(std::get<HandshakeAck>(ack.message).ret_code == 0);
  }
  void start(bool imu = false) {
    handshake();
    if (imu) command(SetImuRateRequest{ImuRate::hz200});
    command(SamplingRequest{true});
  }
  void poll() { logic.poll(now, control, data); }
  // Polls every `step` for `d`; heartbeats every 100 ms if asked to.
  void run_for(SteadyClock::duration d, SteadyClock::duration step = 1ms, bool heartbeat = true) {
    const SteadyTime end = now + d;
    SteadyTime last_heartbeat = now;
    while (now < end) {
      now += step;
      if (heartbeat && now - last_heartbeat >= 100ms) {
        logic.on_command_datagram(now, kHostCmd, frame_of(HeartbeatRequest{}, ++seq), control);
        last_heartbeat = now;
      }
      poll();
    }
  }
  std::size_t broadcasts_sent() {
    std::size_t n = 0;
    for (const auto& d : control.take()) {
      const auto s = decode_sent(d);
      if (holds<BroadcastMessage>(s)) {
        CHECK(d.to == kBroadcastTo);
        ++n;
      }
    }
    return n;
  }

  std::shared_ptr<QueuedPointFeed> queue;
  EmulatorLogic logic;
  RecordingSink control;
  RecordingSink data;
  SteadyTime now = kT0;
  std::uint16_t seq = 0;
};

std::int64_t packet_time(const Datagram& d) {
  const auto h = decode_packet_header(d.bytes);
  REQUIRE(h.has_value());
  const auto t = decode_timestamp(h->timestamp_type, h->timestamp);
  REQUIRE(t.has_value());
  return *t;
}

}  // namespace

TEST_CASE("emulator broadcasts at its interval until a host handshakes", "[driver][emulator]") {
  Device d;
  d.poll();
  auto first = d.control.take();
  REQUIRE(first.size() == 1);
  CHECK(first[0].to == kBroadcastTo);
  const auto b = decode_sent(first[0]);
  REQUIRE(holds<BroadcastMessage>(b));
  CHECK(std::get<BroadcastMessage>(b.message).code() == "EMU0HORIZON0001");
  CHECK(std::get<BroadcastMessage>(b.message).device_type == DeviceType::horizon);

  d.run_for(1s, 10ms, false);
  CHECK(d.broadcasts_sent() == 10);
  d.handshake();
  d.run_for(1s, 10ms);
  CHECK(d.broadcasts_sent() == 0);
  CHECK(d.logic.snapshot(d.now).connected);
  CHECK(d.logic.snapshot(d.now).stats.handshakes == 1);
}

TEST_CASE("emulator answers every setup command", "[driver][emulator]") {
  Device d;
  d.handshake();

  auto info = d.command(QueryDeviceInfoRequest{});
  CHECK(std::get<QueryDeviceInfoAck>(info.message).firmware ==
        std::array<std::uint8_t, 4>{6, 10, 0, 0});

  d.logic.set_status_word(1U << 9);
  auto hb = d.command(HeartbeatRequest{});
  CHECK(std::get<HeartbeatAck>(hb.message).work_state == WorkState::normal);
  CHECK(std::get<HeartbeatAck>(hb.message).ack_msg == (1U << 9));

  CHECK(std::get<CoordinateSystemAck>(
            d.command(CoordinateSystemRequest{CoordinateSystem::spherical}).message)
            .ret_code == 0);
  CHECK(std::get<SetReturnModeAck>(d.command(SetReturnModeRequest{ReturnMode::dual}).message)
            .ret_code == 0);
  CHECK(d.logic.snapshot(d.now).data_type == DataType::dual_extended_spherical);
  CHECK(std::get<SetReturnModeAck>(d.command(SetReturnModeRequest{ReturnMode::triple}).message)
            .ret_code == protocol::kRetFail);  // Horizon: no triple return
  CHECK(std::get<GetReturnModeAck>(d.command(GetReturnModeRequest{}).message).mode ==
        ReturnMode::dual);
  d.command(CoordinateSystemRequest{CoordinateSystem::cartesian});
  CHECK(d.logic.snapshot(d.now).data_type == DataType::dual_extended_cartesian);

  CHECK(std::get<GetImuRateAck>(d.command(GetImuRateRequest{}).message).rate == ImuRate::off);
  d.command(SetImuRateRequest{ImuRate::hz200});
  CHECK(std::get<GetImuRateAck>(d.command(GetImuRateRequest{}).message).rate == ImuRate::hz200);

  CHECK(std::get<WriteExtrinsicsAck>(d.command(WriteExtrinsicsRequest{test_extrinsics()}).message)
            .ret_code == 0);
  CHECK(std::get<ReadExtrinsicsAck>(d.command(ReadExtrinsicsRequest{}).message).extrinsics ==
        test_extrinsics());

  CHECK(holds<SetModeAck>(d.command(SetModeRequest{LidarMode::normal})));
  CHECK(holds<UtcSyncAck>(d.command(UtcSyncRequest{UtcTime{24, 5, 1, 12, 0}})));
  CHECK(holds<SamplingAck>(d.command(SamplingRequest{true})));
  CHECK(d.logic.snapshot(d.now).sampling);

  CHECK(holds<DisconnectAck>(d.command(DisconnectRequest{})));
  CHECK_FALSE(d.logic.snapshot(d.now).connected);
  d.poll();
  CHECK(d.broadcasts_sent() == 1);
}

TEST_CASE("emulator takes commands only from its host", "[driver][emulator]") {
  Device d;
  d.handshake();
  const Endpoint other{{127, 0, 0, 7}, 55501};
  HandshakeRequest hs;
  hs.host_ip = other.ip;
  const auto refused = d.command(hs, other);
  CHECK(std::get<HandshakeAck>(refused.message).ret_code == protocol::kRetFail);
  d.logic.on_command_datagram(d.now, other, frame_of(HeartbeatRequest{}, 9), d.control);
  CHECK(d.control.sent.empty());
  const auto snap = d.logic.snapshot(d.now);
  CHECK(snap.stats.refused_handshakes == 1);
  CHECK(snap.stats.ignored_datagrams == 1);
  CHECK(snap.host_data == Endpoint{kHostIp, 56001});
}

TEST_CASE("emulator streams at the real rate, in batches", "[driver][emulator]") {
  for (const auto step : {1ms, 10ms}) {
    Device d;
    d.start(true);
    d.run_for(1s, step);
    const auto sent = d.data.take();
    std::vector<Datagram> points;
    std::vector<Datagram> imu;
    for (const auto& s : sent) (s.to.port == 56002 ? imu : points).push_back(s);
    // Packet 0 goes at once, then one every 96 x 4167 ns: 2500 in the closed second (the first
    // included); IMU every 5 ms: 201.
    CHECK(points.size() == 2500);
    CHECK(imu.size() == 201);
    REQUIRE(points.size() > 2);
    const std::int64_t t0 = packet_time(points[0]);
    for (std::size_t k = 0; k < points.size(); ++k) {
      REQUIRE(points[k].to == Endpoint{kHostIp, 56001});
      REQUIRE(points[k].bytes.size() == 1362);
      REQUIRE(packet_time(points[k]) == t0 + static_cast<std::int64_t>(k) * 400'032);
    }
    for (const auto& i : imu) CHECK(i.bytes.size() == 42);
    CHECK(packet_time(imu[1]) - packet_time(imu[0]) == 5'000'000);
  }
}

TEST_CASE("emulator sends IMU packets to the data port when the host shares it",
          "[driver][emulator]") {
  Device d;
  d.handshake(false);
  d.command(SetImuRateRequest{ImuRate::hz200});
  d.command(SamplingRequest{true});
  d.run_for(100ms);
  const auto sent = d.data.take();
  CHECK(std::all_of(sent.begin(), sent.end(), [](const auto& s) { return s.to.port == 56001; }));
  CHECK(std::count_if(sent.begin(), sent.end(),
                      [](const auto& s) { return s.bytes.size() == 42; }) == 21);
}

TEST_CASE("emulator drops its host when heartbeats stop", "[driver][emulator]") {
  Device d;
  d.start();
  d.run_for(1s);  // heartbeats keep it
  CHECK(d.logic.snapshot(d.now).connected);
  d.run_for(400ms, 1ms, false);
  const auto snap = d.logic.snapshot(d.now);
  CHECK_FALSE(snap.connected);
  CHECK_FALSE(snap.sampling);
  CHECK(snap.stats.host_drops == 1);
  CHECK(d.broadcasts_sent() == 1);
}

TEST_CASE("emulator hands points given by code to the host in order", "[driver][emulator]") {
  Device d;
  std::vector<Point> given(100);
  for (std::size_t i = 0; i < given.size(); ++i) {
    given[i].x = 2.0F + 0.01F * static_cast<float>(i);
    given[i].y = -1.0F;
    given[i].z = 0.5F;
    given[i].reflectivity = 77;
    given[i].tag = 0x10;
  }
  d.queue->push(given);
  d.start();
  d.run_for(1ms);
  const auto sent = d.data.take();
  REQUIRE(sent.size() >= 2);
  std::array<Point, kMaxPointsPerPacket> out{};
  const auto first = decode_point_packet(sent[0].bytes, out);
  REQUIRE(first.has_value());
  REQUIRE(first->point_count == 96);
  for (std::size_t i = 0; i < 96; ++i) {
    CHECK(out[i].x == Approx(given[i].x).margin(0.001));
    CHECK(out[i].reflectivity == 77);
    CHECK(out[i].tag == 0x10);
  }
  const auto second = decode_point_packet(sent[1].bytes, out);
  REQUIRE(second.has_value());
  CHECK(out[3].x == Approx(given[99].x).margin(0.001));
  CHECK(out[4].x == 0.0F);  // nothing waiting: no return
  CHECK(d.queue->waiting() == 0);
}

TEST_CASE("emulator falls silent on request", "[driver][emulator]") {
  EmulatorConfig c = test_config();
  c.host_timeout = 3s;
  Device d(c);
  d.start();
  d.run_for(10ms);
  d.data.take();
  d.logic.silence(d.now, 500ms);
  d.run_for(499ms);  // heartbeats sent but not heard
  CHECK(d.data.sent.empty());
  CHECK(d.control.sent.empty());
  CHECK(d.logic.snapshot(d.now).silent);
  d.run_for(20ms);
  const auto after = d.data.take();
  REQUIRE(!after.empty());
  CHECK(d.logic.snapshot(d.now).stats.skipped_packets >= 1240);
  CHECK(d.logic.snapshot(d.now).connected);
}

TEST_CASE("emulator silent longer than its host timeout drops the host", "[driver][emulator]") {
  EmulatorConfig c = test_config();
  c.silence_at = 50ms;
  c.silence_for = 1s;
  Device d(c);
  d.start();
  d.run_for(1100ms);
  const auto snap = d.logic.snapshot(d.now);
  CHECK_FALSE(snap.connected);
  CHECK(snap.stats.silences == 1);
  CHECK(d.broadcasts_sent() >= 1);
}

TEST_CASE("emulator reboots on request", "[driver][emulator]") {
  Device d;
  d.start();
  d.command(SetReturnModeRequest{ReturnMode::dual});
  d.run_for(2s);
  d.control.take();
  d.data.take();
  d.logic.reboot(d.now);
  d.run_for(199ms, 1ms, false);
  CHECK(d.control.sent.empty());
  CHECK(d.data.sent.empty());
  d.run_for(2ms, 1ms, false);
  CHECK(d.broadcasts_sent() == 1);
  const auto snap = d.logic.snapshot(d.now);
  CHECK_FALSE(snap.connected);
  CHECK(snap.return_mode == ReturnMode::first);  // power-on settings
  CHECK(snap.stats.reboots == 1);
  CHECK(d.logic.sensor_time(d.now) < 2'000'000);  // clock restarted
  // The old host is forgotten: its heartbeat gets no answer.
  d.logic.on_command_datagram(d.now, kHostCmd, frame_of(HeartbeatRequest{}, 1), d.control);
  CHECK(d.control.sent.empty());
}

TEST_CASE("emulator pushes abnormal status at 10 Hz", "[driver][emulator]") {
  Device d;
  d.start();
  d.logic.set_status_word(2U << 30);  // system error
  d.run_for(1s);
  std::size_t pushes = 0;
  for (const auto& s : d.control.take()) {
    const auto m = decode_sent(s);
    if (holds<AbnormalStatusMessage>(m)) {
      ++pushes;
      CHECK(s.to == kHostCmd);
      CHECK(std::get<AbnormalStatusMessage>(m.message).status_code == (2U << 30));
    }
  }
  CHECK(pushes == 10);
}

TEST_CASE("fault injector loses, duplicates, reorders and corrupts", "[driver][emulator]") {
  const Endpoint to{{127, 0, 0, 1}, 1};
  auto datagram = [](std::uint8_t k) { return std::vector<std::uint8_t>(20, k); };

  SECTION("loss") {
    FaultInjector f(1, {1.0, 0, 0, 0});
    RecordingSink sink;
    for (std::uint8_t k = 0; k < 10; ++k) f.send(sink, to, datagram(k));
    CHECK(sink.sent.empty());
    CHECK(f.stats().dropped == 10);
  }
  SECTION("duplicates") {
    FaultInjector f(1, {0, 0, 1.0, 0});
    RecordingSink sink;
    for (std::uint8_t k = 0; k < 3; ++k) f.send(sink, to, datagram(k));
    REQUIRE(sink.sent.size() == 6);
    CHECK(sink.sent[0].bytes == sink.sent[1].bytes);
    CHECK(sink.sent[4].bytes == datagram(2));
  }
  SECTION("reordering") {
    FaultInjector f(1, {0, 1.0, 0, 0});
    RecordingSink sink;
    for (std::uint8_t k = 0; k < 4; ++k) f.send(sink, to, datagram(k));
    REQUIRE(sink.sent.size() == 4);
    CHECK(sink.sent[0].bytes == datagram(1));
    CHECK(sink.sent[1].bytes == datagram(0));
    CHECK(sink.sent[2].bytes == datagram(3));
    CHECK(sink.sent[3].bytes == datagram(2));
  }
  SECTION("corruption") {
    FaultInjector f(1, {0, 0, 0, 1.0});
    RecordingSink sink;
    for (std::uint8_t k = 0; k < 50; ++k) f.send(sink, to, datagram(k));
    REQUIRE(sink.sent.size() == 50);
    for (std::uint8_t k = 0; k < 50; ++k) {
      const auto clean = datagram(k);
      std::size_t differing = 0;
      for (std::size_t i = 0; i < clean.size(); ++i) differing += sink.sent[k].bytes[i] != clean[i];
      CHECK(differing == 1);
    }
  }
  SECTION("partial loss is seeded and counted") {
    FaultInjector a(7, {0.3, 0, 0, 0});
    FaultInjector b(7, {0.3, 0, 0, 0});
    RecordingSink sa;
    RecordingSink sb;
    for (int k = 0; k < 1000; ++k) {
      a.send(sa, to, datagram(1));
      b.send(sb, to, datagram(1));
    }
    CHECK(sa.sent.size() + a.stats().dropped == 1000);
    CHECK(sa.sent.size() == sb.sent.size());
    CHECK(a.stats().dropped > 200);
    CHECK(a.stats().dropped < 400);
  }
}

TEST_CASE("emulator applies the configured faults to its data stream", "[driver][emulator]") {
  EmulatorConfig c = test_config();
  c.faults.loss = 0.1;
  Device d(c);
  d.start();
  d.run_for(400ms);
  const auto snap = d.logic.snapshot(d.now);
  CHECK(snap.faults.dropped > 0);
  CHECK(d.data.sent.size() + snap.faults.dropped == snap.stats.point_packets);
}

TEST_CASE("demo scene shows a ground plane and the moving target", "[driver][emulator]") {
  DemoScene scene;
  std::size_t ground = 0;
  std::size_t target = 0;
  std::array<Point, 96> out{};
  const std::int64_t t_start = 2'000'000'000;
  for (int k = 0; k < 250; ++k) {  // 100 ms of packets
    out.fill(Point{});
    PointRequest request{t_start + k * 400'032, 4'167, 96, 1};
    scene.fill(request, out);
    double tx = 0;
    double ty = 0;
    double tz = 0;
    scene.target_at(request.time_ns, tx, ty, tz);
    for (const auto& p : out) {
      if (p.x == 0.0F && p.y == 0.0F && p.z == 0.0F) continue;
      if (std::abs(p.z + 1.5F) < 1e-3F) {
        ++ground;
      } else {
        const double dist = std::hypot(p.x - tx, p.y - ty, p.z - tz);
        CHECK(dist == Approx(0.4).margin(0.01));
        ++target;
      }
    }
  }
  CHECK(ground > 1000);
  CHECK(target > 5);
}
