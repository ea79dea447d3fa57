// Senders that are not the device: a broadcast with the connected device's code from another
// address (as a second "Horizon" on the network would send it), data from another host, and data
// forged with the device's address but another port. `uavtrack run` must stay with its device,
// keep publishing states, and count each of them.

#include <catch2/catch.hpp>

#include "daemon_flight.hpp"
#include "uavtrack/driver/commands.hpp"
#include "uavtrack/driver/control_frame.hpp"

using namespace uavtrack;
using namespace std::chrono_literals;
using daemon_test::DaemonFlight;

namespace {

// A UDP socket bound to `address` (port 0: any) that sends to 127.0.0.1.
class Sender {
 public:
  Sender(const char* address, std::uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, address, &a.sin_addr);
    bound_ = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  }
  ~Sender() { ::close(fd_); }
  bool ok() const { return bound_; }
  bool send(std::uint16_t port, std::span<const std::uint8_t> bytes) const {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to),
                    sizeof to) == static_cast<ssize_t>(bytes.size());
  }

 private:
  int fd_;
  bool bound_ = false;
};

std::vector<std::uint8_t> broadcast_of(const char* code) {
  driver::BroadcastMessage b;
  REQUIRE(b.set_code(code));
  std::array<std::uint8_t, driver::kMaxMessageFrame> frame{};
  const auto n = driver::encode_message(frame, 0, b);
  REQUIRE(n);
  return {frame.begin(), frame.begin() + static_cast<std::ptrdiff_t>(*n)};
}

// A hijacked session left 2.3-2.9 s without states. Under the sanitizers the daemon runs several
// times slower and a busy machine delays a state by more than a scan now and then.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kLongestGapMs = 250.0;
#else
constexpr double kLongestGapMs = 50.0;
#endif

}  // namespace

TEST_CASE("a broadcast with the device's code from elsewhere, five times, leaves no gap") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  DaemonFlight f("daemon-spoof", {}, {});
  auto& link = f.link();
  REQUIRE(f.until_tracking(100, 8s));

  // Where the emulator broadcasts from, but on 127.0.0.2.
  const Sender impostor("127.0.0.2", 65000);
  REQUIRE(impostor.ok());
  const auto broadcast = broadcast_of("EMU0HORIZON0001");
  const std::size_t from = link.states.size();
  for (int i = 0; i < 5; ++i) {
    REQUIRE(impostor.send(55000, broadcast));
    link.pump_for(200ms);
  }
  link.pump_for(1s);
  const std::size_t statuses = link.statuses.size();
  REQUIRE(link.pump_until([&] { return link.statuses.size() >= statuses + 1; }, 3s));

  // States kept coming, one per scan, all tracking.
  REQUIRE(link.states.size() > from + 150);
  double longest_ms = 0.0;
  for (std::size_t i = from + 1; i < link.states.size(); ++i) {
    longest_ms = std::max(longest_ms, std::chrono::duration<double, std::milli>(
                                          link.state_arrivals[i] - link.state_arrivals[i - 1])
                                          .count());
    CHECK(link.states[i].t_ns - link.states[i - 1].t_ns == 10'000'000);
    CHECK(link.states[i].status == track_state_t::STATUS_TRACKING);
  }
  INFO("longest time between two states: " << longest_ms << " ms");
  CHECK(longest_ms <= kLongestGapMs);
  const tracker_status_t& s = link.statuses.back();
  CHECK(s.foreign_broadcasts == 5);
  CHECK(s.device_ip == "127.0.0.1");
  CHECK(s.device_state == tracker_status_t::DEVICE_STREAMING);
  const std::string log = f.daemon().log();
  std::size_t reported = 0;
  for (std::size_t at = log.find("from 127.0.0.2:65000 ignored"); at != std::string::npos;
       at = log.find("from 127.0.0.2:65000 ignored", at + 1))
    ++reported;
  CHECK(reported == 1);  // logged once
}

TEST_CASE("data from another host or another port is dropped and counted by reason") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  DaemonFlight f("daemon-foreign", {}, {});
  auto& link = f.link();
  REQUIRE(f.until_tracking(50, 8s));
  const std::int64_t now = link.states.back().t_ns;
  const Sender stranger("127.0.0.3", 0);
  REQUIRE(stranger.ok());
  constexpr int kStranger = 10'000, kForged = 100;
  for (int i = 0; i < kStranger; ++i) {
    REQUIRE(stranger.send(56001,
                          daemon_test::point_packet_at(now + i * 400'032LL, daemon_test::kHover)));
    if (i % 100 == 99) link.pump_for(5ms);  // 20,000 a second: the socket keeps up
  }
  // The device's address, a port its data does not come from.
  for (int i = 0; i < kForged; ++i)
    REQUIRE(daemon_test::send_as(0x7F000001, 40000, 0x7F000001, 56001,
                                 daemon_test::point_packet_at(now + i, daemon_test::kHover)));
  const auto counted = [&] {
    if (link.statuses.empty()) return false;
    const tracker_status_t& s = link.statuses.back();
    return daemon_test::drop_count(s, "foreign_address") == kStranger &&
           daemon_test::drop_count(s, "foreign_port") == kForged;
  };
  CHECK(link.pump_until(counted, 5s));
  const tracker_status_t& s = link.statuses.back();
  CHECK(daemon_test::drop_count(s, "foreign_address") == kStranger);
  CHECK(daemon_test::drop_count(s, "foreign_port") == kForged);
  CHECK(daemon_test::drop_count(s, "time_ahead") == 0);  // none reached the decoder
  CHECK(link.states.back().status == track_state_t::STATUS_TRACKING);
}
