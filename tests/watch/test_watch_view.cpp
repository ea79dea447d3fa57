// The line `uavtrack watch` prints per period, from the states and status received in it.

#include <catch2/catch.hpp>
#include <string>

#include "watch_view.hpp"

using uavtrack::track_state_t;
using uavtrack::tracker_status_t;
using uavtrack::watch::WatchView;

namespace {

track_state_t tracking_state(double x, std::int64_t latency_ns) {
  track_state_t s{};
  s.status = track_state_t::STATUS_TRACKING;
  s.has_estimate = true;
  s.position[0] = x;
  s.position[1] = -0.5;
  s.position[2] = 1.25;
  s.speed_mps = 4.04;
  for (int i = 0; i < 3; ++i) s.covariance[i][i] = 0.0003;  // sqrt(0.0009) = 0.03 m
  s.latency_ns = latency_ns;
  return s;
}

bool has(const std::string& line, const std::string& part) {
  return line.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("before anything arrives the line says so") {
  WatchView view;
  const std::string line = view.take_line(1.0, 1.0);
  CHECK(has(line, "1.0 s"));
  CHECK(has(line, "no state yet"));
  CHECK(has(line, "no status yet"));
}

TEST_CASE("a period of states gives the last estimate, the rate, the tracking count and latency") {
  WatchView view;
  for (int i = 0; i < 99; ++i) view.on_state(tracking_state(12.0 + 0.01 * i, 200'000 + 1000 * i));
  track_state_t coasting = tracking_state(13.5, 50'000);
  coasting.status = track_state_t::STATUS_COASTING;
  view.on_state(coasting);
  const std::string line = view.take_line(2.0, 1.0);
  INFO(line);
  CHECK(has(line, "coasting"));
  CHECK(has(line, "at (13.50, -0.50, 1.25) m, 4.0 m/s, +-0.03 m"));
  CHECK(has(line, "100 states/s, 99 tracking"));
  CHECK(has(line, "latency max 0.3 ms"));  // 298,000 ns
  CHECK(view.states_total() == 100);

  // The next period starts empty but keeps the last estimate.
  const std::string quiet = view.take_line(3.0, 1.0);
  INFO(quiet);
  CHECK(has(quiet, "at (13.50, -0.50, 1.25) m"));
  CHECK(has(quiet, "| 0 states/s"));
  CHECK_FALSE(has(quiet, "latency"));
}

TEST_CASE("a waiting state has no estimate, the status is summed up and marked when old") {
  WatchView view;
  track_state_t waiting{};
  waiting.status = track_state_t::STATUS_WAITING;
  waiting.latency_ns = -1;
  view.on_state(waiting);
  view.on_state(waiting);
  tracker_status_t status{};
  status.device_state = tracker_status_t::DEVICE_STREAMING;
  status.packet_rate_hz = 2500.2;
  status.lost_packets = 3;
  status.tracks_started = 2;
  status.tracks_lost = 1;
  status.cpu_percent = 3.14;
  view.on_status(status);
  view.on_undecodable();
  const std::string line = view.take_line(1.0, 0.5);
  INFO(line);
  CHECK(has(line, "waiting"));
  CHECK_FALSE(has(line, " at ("));
  CHECK(has(line, "4 states/s, 0 tracking"));  // two in half a second
  CHECK_FALSE(has(line, "latency"));           // none known
  CHECK(has(line, "device streaming, 2500 packets/s, 3 lost, tracks 2 started 1 lost, cpu 3.1%"));
  CHECK(has(line, "1 undecodable"));
  CHECK_FALSE(has(line, "no new status"));
  const std::string later = view.take_line(1.5, 0.5);
  INFO(later);
  CHECK(has(later, "device streaming"));
  CHECK(has(later, "(no new status)"));
  CHECK_FALSE(has(later, "undecodable"));
}
