#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>

#include "read_pacer.hpp"

using uavtrack::live::ReadPacer;
using namespace std::chrono_literals;

namespace {
constexpr std::int64_t kPeriod = 10'000'000;  // 10 ms scans
constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kMargin = std::chrono::nanoseconds(ReadPacer::kMargin).count();
constexpr std::int64_t kT0 = 1'000 * kMs;  // sensor time of the first datagram
constexpr std::int64_t kR0 = 5'000 * kMs;  // its receipt

// The last datagram fed: its receipt, its newest point, and the end of that point's scan.
struct Fed {
  std::int64_t received;
  std::int64_t newest_t;
  std::int64_t scan_end;
};

// Datagrams every 0.4 ms, each ending 0.4 ms of sensor time later, from kT0 up to until_t,
// received `receipt_per_sensor` host ns per sensor ns after kR0.
Fed feed(ReadPacer& p, std::int64_t until_t, double receipt_per_sensor = 1.0) {
  Fed f{kR0, kT0, 0};
  for (std::int64_t t = kT0; t <= until_t; t += 400'000) {
    f = {kR0 + static_cast<std::int64_t>(static_cast<double>(t - kT0) * receipt_per_sensor), t, 0};
    p.observe(f.received, t);
  }
  f.scan_end = (f.newest_t / kPeriod + 1) * kPeriod;
  return f;
}
}  // namespace

TEST_CASE("no pause before the device clock's rate is known") {
  ReadPacer p(kPeriod);
  CHECK(p.quiet(0) == 0ns);
  const Fed f = feed(p, kT0 + 60 * kMs);  // 60 ms
  CHECK(p.quiet(f.received) == 0ns);
}

TEST_CASE("at the device's own rate reads pause until the margin before the scan's end") {
  ReadPacer p(kPeriod);
  // 300 ms of datagrams, the newest point 2.0 ms into its scan (at 1302 ms).
  const Fed f = feed(p, kT0 + 302 * kMs);
  const std::int64_t to_end = f.scan_end - f.newest_t;
  CHECK(p.quiet(f.received).count() == to_end - kMargin);
  // Time that has passed since that datagram came counts.
  CHECK(p.quiet(f.received + 3 * kMs).count() == to_end - kMargin - 3 * kMs);
  // Within the margin of the scan's end: read as datagrams come.
  CHECK(p.quiet(f.received + to_end - kMargin) == 0ns);
  CHECK(p.quiet(f.received + to_end + 5 * kMs) == 0ns);
}

TEST_CASE("a device clock faster than the host's (a capture sent at 10x) gets no pause") {
  ReadPacer p(kPeriod);
  const Fed f = feed(p, kT0 + 3'000 * kMs, 0.1);
  CHECK(p.quiet(f.received) == 0ns);
}

TEST_CASE("a device clock slower than the host's by more than 1 % gets no pause") {
  ReadPacer p(kPeriod);
  const Fed f = feed(p, kT0 + 301 * kMs, 1.05);
  CHECK(p.quiet(f.received) == 0ns);
}

TEST_CASE("a datagram that came late does not move the next one's due time") {
  ReadPacer p(kPeriod);
  const Fed f = feed(p, kT0 + 302 * kMs);
  const std::int64_t lag = f.received - f.newest_t;
  // The next datagram 3 ms late (the device or the network held it).
  const std::int64_t late = f.newest_t + 400'000 + lag + 3 * kMs;
  p.observe(late, f.newest_t + 400'000);
  CHECK(p.quiet(late).count() == f.scan_end + lag - late - kMargin);
}

TEST_CASE("a new sensor clock starts the rate's measure again") {
  ReadPacer p(kPeriod);
  const Fed f = feed(p, kT0 + 300 * kMs);
  REQUIRE(p.quiet(f.received) > 0ns);
  p.observe(f.received + kMs, 20 * kMs);  // the device restarted: its clock back near zero
  CHECK(p.quiet(f.received + kMs) == 0ns);
}

TEST_CASE("a late packet's older point changes nothing") {
  ReadPacer p(kPeriod);
  const Fed f = feed(p, kT0 + 302 * kMs);
  const auto before = p.quiet(f.received + kMs);
  REQUIRE(before > 0ns);
  p.observe(f.received + kMs, f.newest_t - 5 * kMs);  // a packet 5 ms late, reordered on the way
  CHECK(p.quiet(f.received + kMs) == before);
}

TEST_CASE("a datagram without a new point changes nothing") {
  ReadPacer p(kPeriod);
  const Fed f = feed(p, kT0 + 302 * kMs);
  const auto before = p.quiet(f.received + kMs);
  p.observe(f.received + kMs, f.newest_t);  // an IMU packet: the newest point is the same
  CHECK(p.quiet(f.received + kMs) == before);
  p.observe(f.received + kMs, 0);  // nothing pushed yet
  CHECK(p.quiet(f.received + kMs) == before);
}
