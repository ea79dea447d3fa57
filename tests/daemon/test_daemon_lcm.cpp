// The daemon as it runs on the vehicle: `uavtrack emulate` streams a synthetic flight and
// `uavtrack run` tracks it from its configuration file, both real processes in a private network
// namespace; the test listens and commands over LCM's UDP multicast in the same namespace.

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>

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
constexpr double kSeconds = 8.0;  // of flight in the capture: 800 scans

Eigen::Vector3d position_of(const track_state_t& s) {
  return {s.position[0], s.position[1], s.position[2]};
}

track_command_t command(std::int8_t kind) {
  track_command_t c{};
  c.source = "test";
  c.kind = kind;
  return c;
}

}  // namespace

TEST_CASE("the daemon tracks an emulated flight, obeys and refuses commands, stops on SIGTERM") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  TempDir dir("daemon-lcm");
  capture::SyntheticCaptureSpec spec;
  spec.stream.seed = 23;
  spec.trajectory = synthetic::circle({9.0, 0.0, 1.5}, 5.0, 4.0);
  spec.seconds = kSeconds;
  REQUIRE(
      capture::write_synthetic_capture(spec, dir.file("flight.pcap"), dir.file("flight.tum")).ok);
  const pipeline::TumTrajectory truth = pipeline::read_tum(dir.file("flight.tum"));
  REQUIRE(truth.error.empty());
  const auto truth_at = [&](std::int64_t t_ns) { return core::interpolate(truth.poses, t_ns); };
  const std::int64_t first_ns = truth.poses.front().t_ns;
  const std::int64_t last_ns = truth.poses.back().t_ns;
  {
    std::ofstream cfg(dir.file("uavtrack.yaml"));
    cfg << daemon_test::position_start_config(*truth_at(first_ns));
  }

  const daemon_test::PrivateNetns ns("uavtrack-daemon-test-" + std::to_string(getpid()));
  REQUIRE(ns.ok());
  DaemonLcmLink link(kUrl);
  REQUIRE(link.good());

  ChildProcess daemon({UAVTRACK_BINARY, "run", "--config", dir.file("uavtrack.yaml")},
                      dir.file("run.log"));
  // Looping, so that the daemon still streams when it is stopped; the first pass is checked.
  ChildProcess emulator({UAVTRACK_BINARY, "emulate", "--capture", dir.file("flight.pcap"), "--loop",
                         "--broadcast-interval", "0.1"},
                        dir.file("emulate.log"));
  REQUIRE(daemon.started());
  REQUIRE(emulator.started());
  const daemon_test::LogsOnFailure logs({&daemon, &emulator});

  const auto tracking = [](const track_state_t& s) {
    return s.status == track_state_t::STATUS_TRACKING;
  };
  const auto last_status = [&] { return link.statuses.back(); };

  // Tracking from the configured start.
  REQUIRE(
      link.pump_until([&] { return link.states.size() >= 200 && link.statuses.size() >= 2; }, 8s));
  CHECK(tracking(link.states.back()));
  const tracker_status_t before = last_status();
  CHECK(before.device_state == tracker_status_t::DEVICE_STREAMING);
  CHECK(before.tracks_started == 1);
  CHECK(before.init_mode == track_command_t::INIT_POSITION);

  // Malformed commands: refused and reported, nothing else changes.
  track_command_t nan_start = command(track_command_t::KIND_START);
  nan_start.position[0] = std::numeric_limits<double>::quiet_NaN();
  link.send(nan_start);
  link.send(command(9));
  track_command_t bad_mode = command(track_command_t::KIND_SET_INIT_MODE);
  bad_mode.init_mode = 7;
  link.send(bad_mode);
  const std::size_t refused_from = link.states.size();
  REQUIRE(link.pump_until([&] { return last_status().commands_refused == 3; }, 3s));
  const tracker_status_t refused = last_status();
  CHECK(refused.commands_accepted == 0);
  CHECK(!refused.last_refusal.empty());
  CHECK(refused.tracks_started == 1);
  CHECK(refused.init_mode == track_command_t::INIT_POSITION);
  for (std::size_t i = refused_from; i < link.states.size(); ++i) CHECK(tracking(link.states[i]));

  // Bytes that any host on the group can send: the 28-byte packets whose source length (0 or
  // 0xFFFFFFFF) made lcm-gen's decoder throw and abort the daemon, then random payloads behind the
  // command type's fingerprint. Each is refused and counted; the states go on.
  std::vector<std::uint8_t> crash(static_cast<std::size_t>(command(2).getEncodedSize()));
  command(2).encode(crash.data(), 0, static_cast<int>(crash.size()));
  crash.resize(28);
  std::int64_t hostile = 0;
  for (const std::uint8_t length_byte : {std::uint8_t{0x00}, std::uint8_t{0xFF}}) {
    for (std::size_t i = 16; i < 20; ++i) crash[i] = length_byte;
    link.send_raw(crash);
    ++hostile;
  }
  std::mt19937 rng(14);
  std::uniform_int_distribution<int> byte(0, 255), size(8, 120);
  for (int i = 0; i < 1000; ++i) {
    std::vector<std::uint8_t> b(static_cast<std::size_t>(size(rng)));
    for (auto& x : b) x = static_cast<std::uint8_t>(byte(rng));
    std::copy(crash.begin(), crash.begin() + 8, b.begin());
    link.send_raw(b);
    ++hostile;
    if (i % 50 == 49) link.pump_for(20ms);  // the daemon's command queue holds 100 messages
  }
  const std::size_t hostile_from = link.states.size();
  REQUIRE(link.pump_until([&] { return last_status().commands_refused == 3 + hostile; }, 5s));
  REQUIRE(link.pump_until([&] { return link.states.size() > hostile_from + 50; }, 2s));
  CHECK(last_status().commands_accepted == 0);
  CHECK(tracking(link.states.back()));

  // A start where there is nothing: the next states are there.
  const Eigen::Vector3d empty_spot(6.0, -6.0, 4.0);
  track_command_t away = command(track_command_t::KIND_START);
  away.position[0] = empty_spot.x();
  away.position[1] = empty_spot.y();
  away.position[2] = empty_spot.z();
  const std::size_t away_from = link.states.size();
  link.send(away);
  REQUIRE(link.pump_until(
      [&] {
        return link.states.size() > away_from &&
               (position_of(link.states.back()) - empty_spot).norm() < 0.5;
      },
      1s));
  // Back onto the UAV: where the truth says it is one scan after the newest state, moving as it
  // moves.
  const std::int64_t t_next = link.states.back().t_ns + 10'000'000;
  const Eigen::Vector3d p_next = *truth_at(t_next);
  const Eigen::Vector3d v_next = (*truth_at(t_next + 10'000'000) - p_next) / 0.01;
  track_command_t back = command(track_command_t::KIND_START);
  for (int k = 0; k < 3; ++k) {
    back.position[k] = p_next[k];
    back.velocity[k] = v_next[k];
  }
  const std::size_t back_from = link.states.size();
  link.send(back);
  REQUIRE(link.pump_until([&] { return last_status().tracks_started == 3; }, 3s));
  CHECK(last_status().commands_accepted == 2);
  REQUIRE(link.states.size() > back_from);
  // The states between the two starts stayed at the empty spot (coasting there, not tracking).
  std::size_t at_spot = 0;
  for (std::size_t i = away_from; i < back_from; ++i)
    if ((position_of(link.states[i]) - empty_spot).norm() < 0.5) ++at_spot;
  CHECK(at_spot >= 1);

  // The rest of the first pass, then a stop while the second pass streams.
  REQUIRE(link.pump_until([&] { return link.states.back().t_ns > last_ns + 300'000'000; }, 10s));
  const auto term_sent = std::chrono::steady_clock::now();
  daemon.signal(SIGTERM);
  const auto exit_status = daemon.wait_exit(3s);
  const auto stop_time = std::chrono::steady_clock::now() - term_sent;
  REQUIRE(exit_status.has_value());
  CHECK(WIFEXITED(*exit_status));
  CHECK(WEXITSTATUS(*exit_status) == 0);
  CHECK(stop_time < 1s);  // part of the service's contract (systemd's stop timeout is not)

  // Every scan of the first pass as a state (at least 99%), at 100 Hz of sensor time.
  std::vector<const track_state_t*> pass;
  for (const auto& s : link.states)
    if (s.t_ns > first_ns && s.t_ns <= last_ns + 10'000'000) pass.push_back(&s);
  const auto scans = static_cast<std::size_t>(kSeconds * 100.0);
  CHECK(pass.size() >= scans * 99 / 100);
  REQUIRE(pass.size() > 100);
  const double rate_hz = static_cast<double>(pass.size() - 1) /
                         (1e-9 * static_cast<double>(pass.back()->t_ns - pass.front()->t_ns));
  CHECK(rate_hz == Approx(100.0).epsilon(0.02));
  for (std::size_t i = 1; i < pass.size(); ++i) CHECK(pass[i]->sequence > pass[i - 1]->sequence);

  // Within 10 cm of the truth while tracking the UAV (the first 0.1 s, the time at the empty
  // spot and 0.3 s after starting back on it excluded).
  const std::int64_t away_ns = link.states[away_from].t_ns;
  const std::int64_t settled_ns = link.states[back_from].t_ns + 300'000'000;
  std::size_t checked = 0;
  std::size_t within_10cm = 0;
  double worst = 0.0;
  for (const track_state_t* s : pass) {
    if (s->t_ns < first_ns + 100'000'000) continue;  // the first scan may be partial
    if (s->t_ns >= away_ns - 20'000'000 && s->t_ns < settled_ns) continue;
    INFO("state at " << 1e-9 * static_cast<double>(s->t_ns - first_ns) << " s: status "
                     << int{s->status});
    CHECK(tracking(*s));
    const auto p = truth_at(s->t_ns);
    if (!p || !tracking(*s)) continue;
    const double e = (position_of(*s) - *p).norm();
    worst = std::max(worst, e);
    within_10cm += e < 0.10 ? 1 : 0;
    ++checked;
  }
  // The tracker's own error on this flight peaks near 10 cm for a few scans (near t = 2 s, before
  // any command): 99% within 10 cm, none beyond 15 cm.
  INFO("largest error " << worst << " m; " << within_10cm << " of " << checked
                        << " states within 10 cm");
  CHECK(checked > 500);
  CHECK(within_10cm >= checked * 99 / 100);
  CHECK(worst < 0.15);

  // The status at 1 Hz (the daemon's uptime clock).
  REQUIRE(link.statuses.size() >= 4);
  for (std::size_t i = 1; i < link.statuses.size(); ++i) {
    const double dt =
        1e-9 * static_cast<double>(link.statuses[i].uptime_ns - link.statuses[i - 1].uptime_ns);
    CHECK(dt == Approx(1.0).epsilon(0.2));
    CHECK(link.statuses[i].sequence == link.statuses[i - 1].sequence + 1);
  }
  emulator.signal(SIGTERM);
  CHECK(emulator.wait_exit(3s).has_value());
}
