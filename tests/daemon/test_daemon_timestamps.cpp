// Timestamps from the network are untrusted: a point packet with a time far ahead, far behind or
// wild, forged from the device's own address and port, and the emulator corrupting 2% of its
// packets for 10 s. `uavtrack run` must keep tracking, publish no state outside the stream's time
// and count lost only what was really withheld.

#include <catch2/catch.hpp>

#include "daemon_flight.hpp"

using namespace uavtrack;
using namespace std::chrono_literals;
using daemon_test::DaemonFlight;

namespace {

constexpr std::uint32_t kLoopback = 0x7F000001;
constexpr std::uint16_t kDaemonDataPort = 56001;
constexpr std::int64_t kScanNs = 10'000'000;

// From the first tracking state on: every state one scan after the previous (nothing outside the
// stream's time, no jump, no hole), and the longest run of states not tracking.
std::size_t check_states(const std::vector<track_state_t>& states) {
  std::size_t first = 0;
  while (first < states.size() && states[first].status != track_state_t::STATUS_TRACKING) ++first;
  REQUIRE(first < states.size());
  std::size_t run = 0, longest = 0, steps_off = 0;
  for (std::size_t i = first + 1; i < states.size(); ++i) {
    if (states[i].t_ns - states[i - 1].t_ns != kScanNs) {
      ++steps_off;
      INFO("state " << i << ": " << states[i - 1].t_ns << " -> " << states[i].t_ns);
      CHECK(states[i].t_ns - states[i - 1].t_ns == kScanNs);
    }
    run = states[i].status == track_state_t::STATUS_TRACKING ? 0 : run + 1;
    longest = std::max(longest, run);
  }
  CHECK(steps_off == 0);
  return longest;
}

}  // namespace

TEST_CASE("packets with a far, a past and a wild time from the device's address change nothing") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  DaemonFlight f("daemon-times", {"--set", "device.imu=false"}, {});
  auto& link = f.link();
  REQUIRE(f.until_tracking(100, 8s));
  const auto port = daemon_test::emulator_data_port(f.emulator().pid());
  REQUIRE(port.has_value());

  // Forged as the device: its address and data source port, points next to the UAV.
  const std::int64_t now = link.states.back().t_ns;
  const Eigen::Vector3d near = daemon_test::kHover + Eigen::Vector3d(0.3, 0.0, 0.0);
  for (const std::int64_t t :
       {now + 500'000'000, now - 2'000'000'000, std::int64_t{100'000} * 1'000'000'000}) {
    REQUIRE(daemon_test::send_as(kLoopback, *port, kLoopback, kDaemonDataPort,
                                 daemon_test::point_packet_at(t, near)));
    link.pump_for(100ms);
  }
  const std::size_t statuses = link.statuses.size();
  REQUIRE(link.pump_until([&] { return link.statuses.size() >= statuses + 2; }, 4s));

  CHECK(check_states(link.states) == 0);
  CHECK(link.states.back().status == track_state_t::STATUS_TRACKING);
  const tracker_status_t& s = link.statuses.back();
  CHECK(daemon_test::drop_count(s, "time_ahead") == 2);
  CHECK(daemon_test::drop_count(s, "time_behind") == 1);
  CHECK(s.clock_restarts == 0);
  CHECK(s.tracks_lost == 0);
  CHECK(daemon_test::drop_count(s, "foreign_port") == 0);  // they did pass as the device's
  const auto sent = f.stop_emulator();
  REQUIRE(sent.has_value());
  CHECK(static_cast<unsigned long long>(s.lost_packets) <= sent->lost + sent->skipped);
}

TEST_CASE("the emulator corrupting 2% of its packets for 10 s does not derail the track") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  DaemonFlight f("daemon-corrupt", {"--set", "device.imu=false"},
                 {"--corrupt", "0.02", "--loss", "0.02", "--seed", "14"});
  auto& link = f.link();
  REQUIRE(f.until_tracking(50, 8s));
  const std::size_t from = link.states.size();
  link.pump_for(10s);
  const auto sent = f.stop_emulator();
  REQUIRE(sent.has_value());
  // The last packets' status.
  const std::size_t statuses = link.statuses.size();
  REQUIRE(link.pump_until([&] { return link.statuses.size() >= statuses + 2; }, 4s));

  REQUIRE(link.states.size() > from + 900);
  // Tracking throughout, or back within 0.2 s.
  CHECK(check_states(link.states) <= 20);
  const tracker_status_t& s = link.statuses.back();
  INFO("emulator: " << sent->point_packets << " point packets, " << sent->corrupted
                    << " corrupted, " << sent->lost << " lost, " << sent->skipped << " skipped");
  WARN("corrupted " << sent->corrupted << " of " << sent->point_packets << ", withheld "
                    << sent->lost + sent->skipped << ", lost_packets " << s.lost_packets
                    << ", time_ahead " << daemon_test::drop_count(s, "time_ahead")
                    << ", time_behind " << daemon_test::drop_count(s, "time_behind")
                    << ", data_type " << daemon_test::drop_count(s, "data_type"));
  CHECK(sent->corrupted > 300);
  CHECK(s.clock_restarts == 0);
  const double withheld = static_cast<double>(sent->lost + sent->skipped);
  CHECK(std::abs(static_cast<double>(s.lost_packets) - withheld) <= std::max(1.0, 0.01 * withheld));
}
