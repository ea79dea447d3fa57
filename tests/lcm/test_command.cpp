#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "command_parser.hpp"
#include "lcm_command_listener.hpp"

using namespace uavtrack::lcm_io;
using uavtrack::track_command_t;

namespace {

track_command_t start_at(double x, double y, double z) {
  track_command_t m{};
  m.kind = track_command_t::KIND_START;
  m.position[0] = x;
  m.position[1] = y;
  m.position[2] = z;
  m.source = "gcs";
  return m;
}

const CommandLimits kLimits{};  // 500 m, 50 m/s, no detection

}  // namespace

TEST_CASE("a start command inside the bounds is accepted with its position and velocity") {
  track_command_t m = start_at(12.5, -3.0, 4.0);
  m.velocity[0] = 1.0;
  m.velocity[2] = -0.5;
  const ParsedCommand p = parse_command(m, kLimits);
  REQUIRE(p.ok());
  CHECK(p.refusal.empty());
  CHECK(p.command->kind == Command::Kind::start);
  CHECK(p.command->position == Eigen::Vector3d(12.5, -3.0, 4.0));
  CHECK(p.command->velocity == Eigen::Vector3d(1.0, 0.0, -0.5));
  CHECK(p.command->source == "gcs");
  CHECK(describe(*p.command) ==
        "start at (12.50, -3.00, 4.00) m, velocity (1.00, 0.00, -0.50) m/s from gcs");
}

TEST_CASE("reset and init-mode commands are accepted") {
  track_command_t m{};
  m.kind = track_command_t::KIND_RESET;
  REQUIRE(parse_command(m, kLimits).ok());
  CHECK(parse_command(m, kLimits).command->kind == Command::Kind::reset);

  m.kind = track_command_t::KIND_SET_INIT_MODE;
  m.init_mode = track_command_t::INIT_POSITION;
  const auto p = parse_command(m, kLimits);
  REQUIRE(p.ok());
  CHECK(p.command->kind == Command::Kind::set_init_mode);
  CHECK(p.command->init_mode == InitMode::position);
  m.init_mode = track_command_t::INIT_COMMAND;
  CHECK(parse_command(m, kLimits).command->init_mode == InitMode::command);
}

TEST_CASE("commands with bad fields are refused with the reason") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* name;
    track_command_t m;
    const char* reason_part;
  };
  std::vector<Case> cases;
  cases.push_back({"NaN x", start_at(nan, 0, 0), "position.x is not a finite number"});
  cases.push_back({"inf z", start_at(0, 0, -inf), "position.z is not a finite number"});
  cases.push_back({"x beyond 500 m", start_at(500.5, 0, 0), "position.x = 500.500 m is outside"});
  cases.push_back({"y beyond -500 m", start_at(0, -1e9, 0), "position.y"});
  {
    track_command_t m = start_at(1, 2, 3);
    m.velocity[1] = nan;
    cases.push_back({"NaN velocity", m, "velocity.y is not a finite number"});
  }
  {
    track_command_t m = start_at(1, 2, 3);
    m.velocity[0] = 51.0;
    cases.push_back({"velocity beyond 50 m/s", m, "velocity.x = 51.000 m/s is outside"});
  }
  {
    track_command_t m{};
    m.kind = 0;
    cases.push_back({"kind 0", m, "unknown command kind 0"});
    m.kind = 42;
    cases.push_back({"kind 42", m, "unknown command kind 42"});
    m.kind = -1;
    cases.push_back({"kind -1", m, "unknown command kind -1"});
  }
  {
    track_command_t m{};
    m.kind = track_command_t::KIND_SET_INIT_MODE;
    m.init_mode = 7;
    cases.push_back({"init mode 7", m, "unknown init mode 7"});
    m.init_mode = track_command_t::INIT_DETECT;
    cases.push_back({"detect unavailable", m, "automatic detection is not available"});
  }
  {
    track_command_t m{};
    m.kind = track_command_t::KIND_RESET;
    m.source = std::string(65, 'a');
    cases.push_back({"long source", m, "source is longer than 64"});
    m.source = "gcs\n";
    cases.push_back({"control character", m, "control characters"});
  }
  for (const auto& c : cases) {
    INFO(c.name);
    const ParsedCommand p = parse_command(c.m, kLimits);
    CHECK_FALSE(p.ok());
    CHECK_THAT(p.refusal, Catch::Contains(c.reason_part));
  }
}

TEST_CASE("bounds come from the limits, detection only when available") {
  CommandLimits l;
  l.max_abs_position_m = 1000.0;
  l.detect_available = true;
  CHECK(parse_command(start_at(900, 0, 0), l).ok());
  CHECK_FALSE(parse_command(start_at(900, 0, 0), kLimits).ok());
  track_command_t m{};
  m.kind = track_command_t::KIND_SET_INIT_MODE;
  m.init_mode = track_command_t::INIT_DETECT;
  REQUIRE(parse_command(m, l).ok());
  CHECK(parse_command(m, l).command->init_mode == InitMode::detect);
}

TEST_CASE("the listener delivers accepted commands and counts refusals (memq)") {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  std::vector<Command> got;
  std::vector<std::string> refusals;
  LcmCommandListener listener(
      lcm, "UAVTRACK_CMD", kLimits, [&](const Command& c) { got.push_back(c); },
      [&](const std::string& r) { refusals.push_back(r); });

  const track_command_t start = start_at(1, 2, 3);
  lcm.publish("UAVTRACK_CMD", &start);
  track_command_t bad = start_at(std::nan(""), 0, 0);
  lcm.publish("UAVTRACK_CMD", &bad);
  track_command_t reset{};
  reset.kind = track_command_t::KIND_RESET;
  reset.source = "ops";
  lcm.publish("UAVTRACK_CMD", &reset);
  // Another channel whose name the command channel's pattern would match unanchored.
  lcm.publish("UAVTRACK_CMD2", &reset);
  // Bytes that are not a track_command_t.
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  lcm.publish("UAVTRACK_CMD", junk, sizeof junk);

  for (int i = 0; i < 10 && listener.counters().received < 4; ++i) listener.poll(50);
  const CommandCounters c = listener.counters();
  CHECK(c.received == 4);
  CHECK(c.accepted == 2);
  CHECK(c.refused == 2);
  CHECK_THAT(c.last_refusal, Catch::Contains("undecodable"));
  CHECK(c.last_command == "undecodable message");
  REQUIRE(got.size() == 2);
  CHECK(got[0].kind == Command::Kind::start);
  CHECK(got[0].position == Eigen::Vector3d(1, 2, 3));
  CHECK(got[1].kind == Command::Kind::reset);
  CHECK(got[1].source == "ops");
  REQUIRE(refusals.size() == 2);
  CHECK_THAT(refusals[0], Catch::Contains("position.x is not a finite number"));
}

TEST_CASE("the listener's own thread receives commands and stops promptly") {
  lcm::LCM mem("memq://");
  std::atomic<int> starts{0};
  LcmCommandListener listener(mem, "UAVTRACK_CMD", kLimits,
                              [&](const Command&) { starts.fetch_add(1); });
  listener.start();
  listener.start();  // idempotent
  const track_command_t start = start_at(1, 1, 1);
  mem.publish("UAVTRACK_CMD", &start);
  for (int i = 0; i < 100 && starts.load() == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto t0 = std::chrono::steady_clock::now();
  listener.stop();
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(1));
  CHECK(starts.load() == 1);
  CHECK(listener.counters().accepted == 1);
}

TEST_CASE("crash packets and random payloads are refused and counted, and the listener goes on") {
  lcm::LCM lcm("memq://");
  REQUIRE(lcm.good());
  int starts = 0;
  LcmCommandListener listener(lcm, "UAVTRACK_CMD", kLimits, [&](const Command&) { ++starts; });
  const track_command_t reset = [] {
    track_command_t m{};
    m.kind = track_command_t::KIND_RESET;
    return m;
  }();
  std::vector<std::uint8_t> crash(static_cast<std::size_t>(reset.getEncodedSize()));
  reset.encode(crash.data(), 0, static_cast<int>(crash.size()));
  crash.resize(28);
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> byte(0, 255), size(0, 120);
  int sent = 0;
  for (const std::uint8_t length_byte : {std::uint8_t{0x00}, std::uint8_t{0xFF}}) {
    for (std::size_t i = 16; i < 20; ++i) crash[i] = length_byte;
    lcm.publish("UAVTRACK_CMD", crash.data(), static_cast<unsigned>(crash.size()));
    ++sent;
  }
  for (int i = 0; i < 1000; ++i) {
    std::vector<std::uint8_t> b(static_cast<std::size_t>(size(rng)));
    for (auto& x : b) x = static_cast<std::uint8_t>(byte(rng));
    if (b.size() >= 8) std::copy(crash.begin(), crash.begin() + 8, b.begin());  // fingerprint
    lcm.publish("UAVTRACK_CMD", b.data(), static_cast<unsigned>(b.size()));
    ++sent;
    listener.poll(0);  // memq's queue holds 100 messages: keep up with the sender
  }
  const track_command_t start = start_at(1, 2, 3);
  lcm.publish("UAVTRACK_CMD", &start);
  ++sent;
  for (int i = 0; i < 20 && listener.counters().received < static_cast<std::uint64_t>(sent); ++i)
    listener.poll(10);
  const CommandCounters c = listener.counters();
  CHECK(c.received == static_cast<std::uint64_t>(sent));
  CHECK(c.refused == static_cast<std::uint64_t>(sent - 1));
  CHECK(c.accepted == 1);
  CHECK(starts == 1);
}
