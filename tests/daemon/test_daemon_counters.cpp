// The status tells the truth under faults: reordered, duplicated and lost packets each counted as
// what they are, and a flood of commands counted to the last one without flooding the log.

#include <catch2/catch.hpp>
#include <uavtrack/track_command_t.hpp>

#include "daemon_flight.hpp"

using namespace uavtrack;
using namespace std::chrono_literals;
using daemon_test::DaemonFlight;

TEST_CASE("reordered, duplicated and lost packets: lost is what was withheld, duplicates counted") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  DaemonFlight f("daemon-faults", {"--set", "device.imu=false"},
                 {"--reorder", "0.1", "--duplicate", "0.05", "--loss", "0.01", "--seed", "9"});
  auto& link = f.link();
  REQUIRE(f.until_tracking(50, 8s));
  link.pump_for(4s);
  const auto sent = f.stop_emulator();
  REQUIRE(sent.has_value());
  const std::size_t statuses = link.statuses.size();
  REQUIRE(link.pump_until([&] { return link.statuses.size() >= statuses + 2; }, 4s));

  const tracker_status_t& s = link.statuses.back();
  INFO("emulator: " << sent->point_packets << " point packets, " << sent->lost << " lost, "
                    << sent->reordered << " reordered, " << sent->duplicated << " duplicated, "
                    << sent->skipped << " skipped");
  REQUIRE(sent->point_packets > 10'000);
  WARN("withheld " << sent->lost + sent->skipped << ", lost_packets " << s.lost_packets
                   << "; reordered " << sent->reordered << ", late_packets " << s.late_packets
                   << "; duplicated " << sent->duplicated << ", duplicate drops "
                   << daemon_test::drop_count(s, "duplicate"));
  const double withheld = static_cast<double>(sent->lost + sent->skipped);
  CHECK(std::abs(static_cast<double>(s.lost_packets) - withheld) <= std::max(1.0, 0.01 * withheld));
  CHECK(daemon_test::drop_count(s, "duplicate") == static_cast<std::int64_t>(sent->duplicated));
  // Each held-back packet comes after the next one (the last may still be held when it stops).
  CHECK(s.late_packets <= static_cast<std::int64_t>(sent->reordered));
  CHECK(s.late_packets + 1 >= static_cast<std::int64_t>(sent->reordered));
  CHECK(daemon_test::drop_count(s, "time_ahead") == 0);
  CHECK(daemon_test::drop_count(s, "time_behind") == 0);
  CHECK(s.clock_restarts == 0);
  std::size_t steps_off = 0;
  for (std::size_t i = 1; i < link.states.size(); ++i)
    steps_off += link.states[i].t_ns - link.states[i - 1].t_ns == 10'000'000 ? 0 : 1;
  CHECK(steps_off == 0);  // one state per scan, none outside the stream's time
}

TEST_CASE("a flood of 10,000 commands a second is counted to the last one, logged once a second") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  DaemonFlight f("daemon-flood", {}, {});
  auto& link = f.link();
  REQUIRE(f.until_tracking(50, 8s));
  track_command_t bad{};
  bad.source = "flood";
  bad.kind = 9;  // no such kind: refused
  constexpr int kSent = 20'000;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kSent; ++i) {
    link.send(bad);
    if (i % 100 == 99)  // 10,000 a second
      std::this_thread::sleep_until(start + std::chrono::milliseconds((i + 1) / 10));
  }
  const auto counted = [&] {
    if (link.statuses.empty()) return false;
    const tracker_status_t& s = link.statuses.back();
    return s.commands_refused + s.commands_dropped == kSent;
  };
  CHECK(link.pump_until(counted, 5s));
  const tracker_status_t& s = link.statuses.back();
  CHECK(s.commands_accepted == 0);
  CHECK(s.commands_refused + s.commands_dropped == kSent);
  CHECK(link.states.back().status == track_state_t::STATUS_TRACKING);
  const std::string log = f.daemon().log();
  std::size_t lines = 0;
  for (std::size_t at = log.find("command refused"); at != std::string::npos;
       at = log.find("command refused", at + 1))
    ++lines;
  WARN(lines << " refusal lines for " << kSent << " commands over about 2 s: refused "
             << s.commands_refused << ", dropped " << s.commands_dropped);
  CHECK(lines >= 2);
  CHECK(lines <= 5);
}
