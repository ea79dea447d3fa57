#include <catch2/catch.hpp>
#include <cmath>

#include "lcm_publishers.hpp"
#include "lcm_test_support.hpp"
#include "state_message.hpp"

using uavtrack::core::TrackStatus;
using uavtrack::lcm_io::fill_state_message;
using uavtrack::lcm_io::make_state_message;
using uavtrack::pipeline::PublishedState;

namespace {

PublishedState sample_state() {
  PublishedState s;
  auto& t = s.state;
  t.t_ns = 1'700'000'000'123'456'789;
  t.scan_index = 4321;
  t.status = TrackStatus::coasting;
  t.has_estimate = true;
  t.position = {1.5, -2.25, 3.0};
  t.velocity = {0.5, 0.25, -0.125};
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) t.covariance(r, c) = 10.0 * r + c + 0.5;
  }
  t.speed_mps = std::sqrt(0.5 * 0.5 + 0.25 * 0.25);
  t.has_heading = true;
  t.heading_rad = 0.4636;
  t.turn_rate_radps = -0.2;
  t.omega = 0.73;
  t.ast = {true, true, 3, 17, 1.25, false};
  t.adt = {true, false, 42, 160, 0.0, true};
  s.sequence = 99;
  s.latency_ns = 812'000;
  return s;
}

}  // namespace

TEST_CASE("every field of the state reaches track_state_t") {
  const PublishedState s = sample_state();
  const uavtrack::track_state_t m = make_state_message(s);
  CHECK(m.t_ns == s.state.t_ns);
  CHECK(m.utime == 1'700'000'000'123'456);
  CHECK(m.sequence == 99);
  CHECK(m.scan_index == 4321);
  CHECK(m.status == uavtrack::track_state_t::STATUS_COASTING);
  CHECK(m.has_estimate);
  CHECK_FALSE(m.scan_rejected);
  CHECK(m.position[0] == 1.5);
  CHECK(m.position[1] == -2.25);
  CHECK(m.position[2] == 3.0);
  CHECK(m.velocity[0] == 0.5);
  CHECK(m.velocity[1] == 0.25);
  CHECK(m.velocity[2] == -0.125);
  // Row-major: covariance[row][col], position then velocity.
  CHECK(m.covariance[0][0] == 0.5);
  CHECK(m.covariance[0][5] == 5.5);
  CHECK(m.covariance[5][0] == 50.5);
  CHECK(m.covariance[3][4] == 34.5);
  CHECK(m.speed_mps == s.state.speed_mps);
  CHECK(m.has_heading);
  CHECK(m.heading_rad == 0.4636);
  CHECK(m.turn_rate_radps == -0.2);
  CHECK(m.omega == 0.73);
  CHECK(m.ast.active);
  CHECK(m.ast.measured);
  CHECK_FALSE(m.ast.gated_out);
  CHECK(m.ast.window_scans == 3);
  CHECK(m.ast.points == 17);
  CHECK(m.ast.nis == 1.25);
  CHECK(m.adt.window_scans == 42);
  CHECK(m.adt.points == 160);
  CHECK_FALSE(m.adt.measured);
  CHECK(m.adt.gated_out);
  CHECK(m.latency_ns == 812'000);
}

TEST_CASE("each track status has its own constant") {
  using uavtrack::lcm_io::to_lcm_status;
  CHECK(to_lcm_status(TrackStatus::waiting) == uavtrack::track_state_t::STATUS_WAITING);
  CHECK(to_lcm_status(TrackStatus::tracking) == uavtrack::track_state_t::STATUS_TRACKING);
  CHECK(to_lcm_status(TrackStatus::coasting) == uavtrack::track_state_t::STATUS_COASTING);
  CHECK(to_lcm_status(TrackStatus::lost) == uavtrack::track_state_t::STATUS_LOST);
}

TEST_CASE("a model without heading publishes zero heading and turn rate") {
  PublishedState s = sample_state();
  s.state.has_heading = false;
  const auto m = make_state_message(s);
  CHECK_FALSE(m.has_heading);
  CHECK(m.heading_rad == 0.0);
  CHECK(m.turn_rate_radps == 0.0);
}

TEST_CASE("sensor times before the epoch round down to microseconds") {
  PublishedState s = sample_state();
  s.state.t_ns = -1500;
  CHECK(make_state_message(s).utime == -2);
}

TEST_CASE("the state publisher's messages decode to the same state through LCM (memq)") {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  uavtrack::lcm_test::Collector<uavtrack::track_state_t> rx(lcm, "UAVTRACK_STATE");
  uavtrack::lcm_io::LcmStatePublisher pub(lcm, "UAVTRACK_STATE");
  PublishedState s = sample_state();
  pub.on_state(s);
  s.sequence = 100;
  s.state.status = TrackStatus::tracking;
  pub.on_state(s);
  REQUIRE(rx.wait_for(2));
  CHECK(pub.published() == 2);
  CHECK(pub.failures() == 0);
  const uavtrack::track_state_t expected = make_state_message(sample_state());
  const auto& got = rx.messages[0];
  CHECK(got.t_ns == expected.t_ns);
  CHECK(got.sequence == 99);
  CHECK(rx.messages[1].sequence == 100);
  CHECK(rx.messages[1].status == uavtrack::track_state_t::STATUS_TRACKING);
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) CHECK(got.covariance[r][c] == expected.covariance[r][c]);
  }
  CHECK(got.ast.points == 17);
  CHECK(got.adt.window_scans == 42);
  CHECK(got.latency_ns == 812'000);
}

TEST_CASE("the state publisher publishes only on its channel") {
  lcm::LCM lcm("memq://");
  uavtrack::lcm_test::Collector<uavtrack::track_state_t> other(lcm, "OTHER");
  uavtrack::lcm_test::Collector<uavtrack::track_state_t> mine(lcm, "MY_STATE");
  uavtrack::lcm_io::LcmStatePublisher pub(lcm, "MY_STATE");
  pub.on_state(sample_state());
  REQUIRE(mine.wait_for(1));
  other.wait_for(1, std::chrono::milliseconds(100));
  CHECK(other.messages.empty());
}
