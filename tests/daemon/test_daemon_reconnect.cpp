// Pulling the LiDAR's plug: the emulator falls silent for 3 s (no data, no answers, no
// broadcasts) while `uavtrack run` tracks a hovering UAV; the daemon reports the device lost,
// reconnects by itself and tracks again. Real processes in a private network namespace, LCM over
// UDP multicast inside it.

#include <catch2/catch.hpp>
#include <fstream>

#include "daemon_lcm_link.hpp"
#include "daemon_process.hpp"
#include "daemon_test_config.hpp"
#include "synthetic_capture.hpp"
#include "temp_dir.hpp"
#include "tum_reader.hpp"

using namespace uavtrack;
using namespace std::chrono_literals;
using daemon_test::ChildProcess;
using daemon_test::DaemonLcmLink;

namespace {
constexpr const char* kUrl = daemon_test::kLcmUrl;
}

TEST_CASE("after 3 s without the LiDAR the daemon reconnects by itself and tracks again") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  TempDir dir("daemon-reconnect");
  const Eigen::Vector3d hover(10.0, 2.0, 1.5);
  capture::SyntheticCaptureSpec spec;
  spec.stream.seed = 29;
  spec.trajectory = synthetic::straight(hover, Eigen::Vector3d::Zero());
  spec.seconds = 6.0;  // more than is streamed: packets due while silent are not sent
  REQUIRE(capture::write_synthetic_capture(spec, dir.file("hover.pcap"), dir.file("hover.tum")).ok);
  {
    std::ofstream cfg(dir.file("uavtrack.yaml"));
    cfg << daemon_test::position_start_config(hover);
  }

  const daemon_test::PrivateNetns ns("uavtrack-reconnect-test-" + std::to_string(getpid()));
  REQUIRE(ns.ok());
  DaemonLcmLink link(kUrl);
  REQUIRE(link.good());
  ChildProcess daemon({UAVTRACK_BINARY, "run", "--config", dir.file("uavtrack.yaml")},
                      dir.file("run.log"));
  ChildProcess emulator(
      {UAVTRACK_BINARY, "emulate", "--capture", dir.file("hover.pcap"), "--broadcast-interval",
       "0.1", "--silence-at", "2.5", "--silence-for", "3"},
      dir.file("emulate.log"));
  REQUIRE(daemon.started());
  REQUIRE(emulator.started());
  const daemon_test::LogsOnFailure logs({&daemon, &emulator});

  // The device states the status reports went through, repeats left out.
  const auto device_states = [&] {
    std::vector<std::int8_t> seen;
    for (const auto& st : link.statuses)
      if (seen.empty() || seen.back() != st.device_state) seen.push_back(st.device_state);
    return seen;
  };
  const auto went_through = [&](std::vector<std::int8_t> pattern) {
    const auto seen = device_states();
    std::size_t k = 0;
    for (std::int8_t d : seen)
      if (k < pattern.size() && d == pattern[k]) ++k;
    return k == pattern.size();
  };
  using S = tracker_status_t;
  REQUIRE(link.pump_until([&] { return went_through({S::DEVICE_STREAMING}); }, 5s));
  REQUIRE(link.pump_until([&] { return went_through({S::DEVICE_STREAMING, S::DEVICE_LOST}); }, 6s));
  const std::size_t states_before = link.states.size();
  REQUIRE(states_before > 50);
  CHECK(link.states.back().status == track_state_t::STATUS_TRACKING);
  REQUIRE(link.pump_until(
      [&] {
        return went_through({S::DEVICE_STREAMING, S::DEVICE_LOST, S::DEVICE_STREAMING});
      },
      8s));
  // One second of states after the reconnection.
  REQUIRE(link.pump_until([&] { return link.states.size() >= states_before + 100; }, 3s));

  const pipeline::TumTrajectory truth = pipeline::read_tum(dir.file("hover.tum"));
  REQUIRE(truth.error.empty());
  std::size_t tracked_after = 0;
  for (std::size_t i = states_before + 50; i < link.states.size(); ++i) {
    const track_state_t& s = link.states[i];
    CHECK(s.status == track_state_t::STATUS_TRACKING);
    const auto p = core::interpolate(truth.poses, s.t_ns);
    if (!p || s.status != track_state_t::STATUS_TRACKING) continue;
    const Eigen::Vector3d e(s.position[0] - p->x(), s.position[1] - p->y(), s.position[2] - p->z());
    CHECK(e.norm() < 0.10);
    ++tracked_after;
  }
  CHECK(tracked_after >= 50);
  const tracker_status_t& last = link.statuses.back();
  CHECK(last.track_status == track_state_t::STATUS_TRACKING);
  CHECK(last.broadcast_code == "EMU0HORIZON0001");

  daemon.signal(SIGTERM);
  const auto exit_status = daemon.wait_exit(3s);
  REQUIRE(exit_status.has_value());
  CHECK(WIFEXITED(*exit_status));
  CHECK(WEXITSTATUS(*exit_status) == 0);
  emulator.signal(SIGTERM);
  CHECK(emulator.wait_exit(3s).has_value());
}
