// DeviceSession against the emulator over real UDP on loopback. The emulator sits on 127.0.0.2,
// the host on 127.0.0.1, a stranger on 127.0.0.3; every port is ephemeral, so tests can run in
// parallel.
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <catch2/catch.hpp>
#include <mutex>
#include <thread>
#include <vector>

#include "protocol_test_support.hpp"
#include "uavtrack/driver/device_session.hpp"
#include "uavtrack/driver/discovery.hpp"
#include "uavtrack/driver/emulator/emulator.hpp"

using namespace uavtrack::driver;
using namespace uavtrack::driver::emulator;
using namespace std::chrono_literals;
using Kind = SessionEvent::Kind;
using uavtrack::core::Point;

namespace {

constexpr Ipv4 kDeviceIp{127, 0, 0, 2};

template <class Pred>
bool wait_until(Pred pred, std::chrono::milliseconds timeout) {
  const auto end = SteadyClock::now() + timeout;
  while (SteadyClock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return pred();
}

// What the session's callbacks saw (they run on the session's thread).
struct Recorder {
  void point_packet(const PointPacket& /*packet*/, std::span<const Point> points) {
    const std::lock_guard lock(mutex);
    ++packets;
    for (const auto& p : points) {
      if (p.x != 0.0F || p.y != 0.0F || p.z != 0.0F) returns.push_back(p);
    }
  }
  void imu(const ImuPacket& /*packet*/) {
    const std::lock_guard lock(mutex);
    ++imu_packets;
  }
  void event(const SessionEvent& e) {
    const std::lock_guard lock(mutex);
    events.push_back(e);
  }
  std::size_t count(Kind k) {
    const std::lock_guard lock(mutex);
    return static_cast<std::size_t>(
        std::count_if(events.begin(), events.end(), [k](const auto& e) { return e.kind == k; }));
  }
  std::optional<SessionEvent> last(Kind k) {
    const std::lock_guard lock(mutex);
    for (auto it = events.rbegin(); it != events.rend(); ++it) {
      if (it->kind == k) return *it;
    }
    return std::nullopt;
  }
  std::size_t packet_count() {
    const std::lock_guard lock(mutex);
    return packets;
  }
  std::size_t imu_count() {
    const std::lock_guard lock(mutex);
    return imu_packets;
  }
  // Every event, one per line, for failure messages.
  std::string transcript() {
    const std::lock_guard lock(mutex);
    std::string out;
    for (const auto& e : events) {
      out += std::string(to_string(e.kind)) + " [" + std::string(to_string(e.state)) + "] " +
             e.text + "\n";
    }
    return out;
  }
  std::vector<Point> returns_copy() {
    const std::lock_guard lock(mutex);
    return returns;
  }

  std::mutex mutex;
  std::size_t packets = 0;
  std::size_t imu_packets = 0;
  std::vector<Point> returns;
  std::vector<SessionEvent> events;
};

DeviceSessionConfig session_config() {
  DeviceSessionConfig c;
  c.broadcast_bind = "127.0.0.1";
  c.broadcast_port = 0;
  c.host_bind = "127.0.0.1";
  c.cmd_port = 0;
  c.data_port = 0;
  c.receive_buffer_bytes = 4 * 1024 * 1024;
  c.session.device_cmd_port = 0;  // the emulator's command port is ephemeral
  c.session.command_timeout = 200ms;
  c.session.heartbeat_period = 100ms;
  c.session.heartbeat_timeout = 300ms;
  c.session.data_timeout = 300ms;
  return c;
}

EmulatorConfig emulator_config(std::uint16_t broadcast_port) {
  EmulatorConfig c;
  c.broadcast_to = {{127, 0, 0, 1}, broadcast_port};
  c.broadcast_interval = 100ms;
  c.host_timeout = 1s;
  c.reboot_duration = 200ms;
  return c;
}

EmulatorNetConfig emulator_net() {
  EmulatorNetConfig n;
  n.device_ip = "127.0.0.2";
  n.cmd_port = 0;
  return n;
}

// A session and an emulator wired to each other.
struct Rig {
  explicit Rig(DeviceSessionConfig sc = session_config())
      : session(
            std::move(sc),
            {[this](const PointPacket& p, std::span<const Point> pts) {
               recorder.point_packet(p, pts);
             },
             [this](const ImuPacket& p) { recorder.imu(p); },
             [this](const SessionEvent& e) { recorder.event(e); },
             [this](std::span<const std::uint8_t>, const Endpoint& from, std::int64_t received_ns) {
               if (from.ip != kDeviceIp) return;
               ++datagrams_from_device;
               // The kernel's receipt time, within a minute of the host's clock now.
               const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count();
               if (received_ns > now - 60'000'000'000 && received_ns <= now) ++datagrams_stamped;
             },
             {}},  // reads as datagrams come
            buffer),
        queue(std::make_shared<QueuedPointFeed>()),
        emulator(emulator_config(session.broadcast_port()),
                 std::make_shared<PointPacketFeed>(queue), emulator_net()) {}

  void start_streaming() {
    session.start();
    emulator.start();
    REQUIRE(wait_until([this] { return session.state() == SessionState::streaming; }, 3s));
  }

  Recorder recorder;
  std::atomic<std::size_t> datagrams_from_device{0};  // raw data datagrams handed over
  std::atomic<std::size_t> datagrams_stamped{0};      // ... with the kernel's receipt time
  std::array<Point, kMaxPointsPerPacket> buffer{};
  DeviceSession session;
  std::shared_ptr<QueuedPointFeed> queue;
  Emulator emulator;
};

}  // namespace

TEST_CASE("discovery lists the devices heard", "[driver][integration]") {
  DiscoveryOptions options;
  options.bind = "127.0.0.1";
  options.port = 0;
  Discoverer discoverer(options);

  EmulatorConfig a = emulator_config(discoverer.port());
  a.broadcast_code = "AAAAAAAAAAAAAA1";
  EmulatorConfig b = emulator_config(discoverer.port());
  b.broadcast_code = "BBBBBBBBBBBBBB2";
  b.device_type = DeviceType::tele15;
  EmulatorNetConfig b_net = emulator_net();
  b_net.device_ip = "127.0.0.4";
  Emulator first(a, nullptr, emulator_net());
  Emulator second(b, nullptr, b_net);
  first.start();
  second.start();

  auto devices = discoverer.listen_for(400ms);
  REQUIRE(devices.size() == 2);
  std::sort(devices.begin(), devices.end(),
            [](const auto& x, const auto& y) { return x.broadcast_code < y.broadcast_code; });
  CHECK(devices[0].broadcast_code == "AAAAAAAAAAAAAA1");
  CHECK(devices[0].type == DeviceType::horizon);
  CHECK(devices[0].from == first.command_endpoint());
  CHECK(devices[0].broadcasts >= 2);
  CHECK(devices[1].broadcast_code == "BBBBBBBBBBBBBB2");
  CHECK(devices[1].type == DeviceType::tele15);
  CHECK(devices[1].from.ip == Ipv4{127, 0, 0, 4});
}

TEST_CASE("session connects to the emulator and points flow", "[driver][integration]") {
  Rig rig;
  std::vector<Point> given(192);
  for (std::size_t i = 0; i < given.size(); ++i) {
    given[i].x = 5.0F + 0.001F * static_cast<float>(i);
    given[i].y = 1.25F;
    given[i].z = -0.5F;
    given[i].reflectivity = 42;
  }
  rig.queue->push(given);
  rig.start_streaming();

  REQUIRE(wait_until([&] { return rig.recorder.returns_copy().size() >= given.size(); }, 2s));
  const auto returns = rig.recorder.returns_copy();
  for (std::size_t i = 0; i < given.size(); ++i) {
    CHECK(returns[i].x == Approx(given[i].x).margin(0.001));
    CHECK(returns[i].y == Approx(1.25F).margin(0.001));
    CHECK(returns[i].reflectivity == 42);
  }
  REQUIRE(wait_until([&rig] { return rig.recorder.imu_count() >= 20; }, 2s));
  REQUIRE(wait_until([&rig] { return rig.session.snapshot().stats.packet_rate_hz > 0.0; }, 2s));
  // Each accepted datagram also reaches on_datagram as raw bytes, points and IMU alike.
  CHECK(rig.datagrams_from_device.load() >= 20);
  CHECK(rig.datagrams_stamped.load() == rig.datagrams_from_device.load());

  const std::size_t seen = rig.recorder.packet_count();  // counted before each callback runs
  const auto snap = rig.session.snapshot();
  INFO(rig.recorder.transcript());
  CHECK(snap.state == SessionState::streaming);
  REQUIRE(snap.device.has_value());
  CHECK(snap.device->broadcast_code == "EMU0HORIZON0001");
  CHECK(snap.device->command_endpoint == rig.emulator.command_endpoint());
  CHECK(snap.device->firmware == std::array<std::uint8_t, 4>{6, 10, 0, 0});
  CHECK(snap.device->extrinsics.has_value());
  CHECK(snap.timestamp_type == TimestampType::none);
  CHECK(snap.work_state == WorkState::normal);
  CHECK(snap.stats.handshakes == 1);
  CHECK(snap.stats.foreign_datagrams == 0);
  CHECK(snap.stats.point_packets >= seen);
  CHECK(rig.recorder.count(Kind::connected) == 1);
  CHECK(rig.recorder.count(Kind::streaming) == 1);

  const auto emu = rig.emulator.snapshot();
  CHECK(emu.connected);
  CHECK(emu.sampling);
  CHECK(emu.imu_rate == ImuRate::hz200);
  CHECK(emu.host_data == Endpoint{{127, 0, 0, 1}, rig.session.data_port()});
  CHECK(rig.emulator.blocked_sends() == 0);

  rig.session.stop();  // stop sampling and disconnect
  REQUIRE(wait_until([&rig] { return !rig.emulator.snapshot().connected; }, 1s));
  CHECK(rig.emulator.snapshot().stats.disconnects == 1);
}

TEST_CASE("session reconnects by itself after the emulator is silent for 3 s",
          "[driver][integration]") {
  Rig rig;
  rig.start_streaming();
  rig.emulator.silence(3s);
  REQUIRE(wait_until([&rig] { return rig.session.state() == SessionState::lost; }, 1s));
  const auto lost = rig.recorder.last(Kind::lost);
  REQUIRE(lost.has_value());
  CHECK(lost->text.find("lost") != std::string::npos);
  // The emulator dropped the host after its 1 s timeout; after the silence it broadcasts and
  // the session handshakes again.
  REQUIRE(wait_until([&rig] { return rig.recorder.count(Kind::reconnected) == 1; }, 5s));
  CHECK(rig.session.state() == SessionState::streaming);
  const auto back = rig.recorder.last(Kind::reconnected);
  CHECK(back->text.find("new handshake") != std::string::npos);
  const auto snap = rig.session.snapshot();
  CHECK(snap.stats.losses == 1);
  CHECK(snap.stats.reconnects == 1);
  CHECK(snap.stats.handshakes == 2);
  const std::size_t before = rig.recorder.packet_count();
  CHECK(wait_until([&] { return rig.recorder.packet_count() > before + 100; }, 2s));
}

TEST_CASE("session resumes without a handshake when the device kept it", "[driver][integration]") {
  Rig rig;
  rig.start_streaming();
  // A gap is measured from the last packet before it: the session must have seen some.
  REQUIRE(wait_until([&rig] { return rig.recorder.packet_count() >= 10; }, 2s));
  rig.emulator.silence(600ms);  // shorter than the emulator's host timeout
  REQUIRE(wait_until([&rig] { return rig.session.state() == SessionState::lost; }, 1s));
  REQUIRE(wait_until([&rig] { return rig.recorder.count(Kind::reconnected) == 1; }, 3s));
  CHECK(rig.recorder.last(Kind::reconnected)->text.find("kept the session") != std::string::npos);
  CHECK(rig.session.snapshot().stats.handshakes == 1);
  const std::size_t before = rig.recorder.packet_count();
  CHECK(wait_until([&] { return rig.recorder.packet_count() > before + 100; }, 2s));
}

TEST_CASE("session handshakes again after the emulator reboots", "[driver][integration]") {
  Rig rig;
  rig.start_streaming();
  rig.emulator.reboot();
  REQUIRE(wait_until([&rig] { return rig.session.snapshot().stats.handshakes == 2; }, 3s));
  REQUIRE(wait_until([&rig] { return rig.session.state() == SessionState::streaming; }, 2s));
  CHECK(rig.recorder.count(Kind::lost) + rig.recorder.count(Kind::device_restarted) >= 1);
  CHECK(rig.recorder.count(Kind::reconnected) == 1);
  const auto emu = rig.emulator.snapshot();
  CHECK(emu.stats.reboots == 1);
  CHECK(emu.stats.handshakes == 2);
  CHECK(emu.sampling);
  const std::size_t before = rig.recorder.packet_count();
  CHECK(wait_until([&] { return rig.recorder.packet_count() > before + 100; }, 2s));
}

TEST_CASE("session drops and counts data from a second source", "[driver][integration]") {
  Rig rig;  // the emulator sends packets without returns
  rig.start_streaming();

  namespace asio = boost::asio;
  asio::io_context io;
  asio::ip::udp::socket stranger(io);
  stranger.open(asio::ip::udp::v4());
  stranger.bind({asio::ip::make_address_v4("127.0.0.3"), 0});
  const asio::ip::udp::endpoint target(asio::ip::make_address_v4("127.0.0.1"),
                                       rig.session.data_port());
  const auto packet = test::point_packet(1'000'000);  // returns at x = 1..96 m
  for (int i = 0; i < 50; ++i) stranger.send_to(asio::buffer(packet), target);

  REQUIRE(wait_until([&rig] { return rig.session.snapshot().stats.foreign_datagrams >= 50; }, 2s));
  CHECK(rig.session.snapshot().stats.foreign_datagrams == 50);
  CHECK(rig.recorder.returns_copy().empty());  // none of the stranger's points got through
  CHECK(rig.session.state() == SessionState::streaming);
}
