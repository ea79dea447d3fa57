// A newcomer's first run without hardware, as README.md's quick start gives it: `uavtrack
// emulate` with no option, `uavtrack run` with the shipped configuration (automatic start) and
// `uavtrack watch`, real processes in a private network namespace. The defaults must find the
// emulator's quadrotor and track it on its circle.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "daemon_process.hpp"
#include "program_output.hpp"
#include "temp_dir.hpp"

using namespace std::chrono_literals;
using uavtrack::daemon_test::ChildProcess;

namespace {

constexpr double kWatchSeconds = 20.0;
// tools/sim/emulator-demo.yaml: a 4 m circle about (12, 0) at z = 0.5 m.
constexpr double kCentreX = 12.0, kRadius = 4.0, kHeight = 0.5;

struct Sighting {
  double x = 0, y = 0, z = 0;
};

// The positions of watch's lines whose status is "tracking".
std::vector<Sighting> tracking_positions(const std::string& text) {
  std::vector<Sighting> out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto at = line.find("tracking at (");
    if (at == std::string::npos) continue;
    Sighting s;
    if (std::sscanf(line.c_str() + at, "tracking at (%lf, %lf, %lf)", &s.x, &s.y, &s.z) == 3)
      out.push_back(s);
  }
  return out;
}

}  // namespace

TEST_CASE("with the defaults the daemon finds the emulator's quadrotor and watch shows the track") {
  if (!uavtrack::daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  TempDir dir("daemon-first-run");
  const uavtrack::daemon_test::PrivateNetns ns("uavtrack-first-run-" + std::to_string(getpid()));
  REQUIRE(ns.ok());
  ChildProcess emulator({UAVTRACK_BINARY, "emulate"}, dir.file("emulate.log"));
  ChildProcess daemon({UAVTRACK_BINARY, "run", "-c", UAVTRACK_CONFIG}, dir.file("run.log"));
  REQUIRE(emulator.started());
  REQUIRE(daemon.started());
  const uavtrack::daemon_test::LogsOnFailure logs({&daemon, &emulator});

  const daemon_test::Output watch =
      daemon_test::run_program(std::string(UAVTRACK_BINARY) + " watch -c " + UAVTRACK_CONFIG +
                               " --seconds " + std::to_string(kWatchSeconds));
  INFO(watch.text);
  CHECK(watch.exit_code == 0);
  CHECK(watch.text.find("device streaming") != std::string::npos);

  // The track starts within the first half and is on the circle from then on.
  const std::vector<Sighting> seen = tracking_positions(watch.text);
  CHECK(seen.size() >= static_cast<std::size_t>(kWatchSeconds / 2));
  for (const Sighting& s : seen) {
    INFO("tracked at " << s.x << ", " << s.y << ", " << s.z);
    CHECK(std::abs(std::hypot(s.x - kCentreX, s.y) - kRadius) < 0.5);
    CHECK(std::abs(s.z - kHeight) < 0.5);
  }

  daemon.signal(SIGTERM);
  emulator.signal(SIGTERM);
  CHECK(daemon.wait_exit(5s).has_value());
  CHECK(emulator.wait_exit(5s).has_value());
}
