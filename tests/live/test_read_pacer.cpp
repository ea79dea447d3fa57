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

// Datagrams every 0.4 ms, each ending 0.4 ms of sensor time later, received `receipt_per_sensor`
// host ns per sensor ns; sensor time starts at t0, the receipt clock at r0. Returns the last
// receipt.
std::int64_t feed(ReadPacer& p, std::int64_t t0, std::int64_t r0, std::int64_t until_t,
                  double receipt_per_sensor = 1.0) {
  std::int64_t r = r0;
  for (std::int64_t t = t0; t <= until_t; t += 400'000) {
    r = r0 + static_cast<std::int64_t>(static_cast<double>(t - t0) * receipt_per_sensor);
    p.observe(r, t);
  }
  return r;
}
}  // namespace

TEST_CASE("no pause before the device clock's rate is known") {
  ReadPacer p(kPeriod);
  CHECK(p.quiet(0) == 0ns);
  const std::int64_t r = feed(p, 1'000 * kMs, 5'000 * kMs, 1'000 * kMs + 60 * kMs);  // 60 ms
  CHECK(p.quiet(r) == 0ns);
}

TEST_CASE("at the device's own rate reads pause until the margin before the scan's end") {
  ReadPacer p(kPeriod);
  // 300 ms of datagrams, the newest point 2.0 ms into its scan (at 1302 ms).
  const std::int64_t t_end = 1'000 * kMs + 302 * kMs;
  const std::int64_t r = feed(p, 1'000 * kMs, 5'000 * kMs, t_end);
  const std::int64_t newest_t = t_end - (t_end - 1'000 * kMs) % 400'000;
  const std::int64_t to_end = (newest_t / kPeriod + 1) * kPeriod - newest_t;
  CHECK(p.quiet(r).count() == to_end - kMargin);
  // Time that has passed since that datagram came counts.
  CHECK(p.quiet(r + 3 * kMs).count() == to_end - kMargin - 3 * kMs);
  // Within the margin of the scan's end: read as datagrams come.
  CHECK(p.quiet(r + to_end - kMargin) == 0ns);
  CHECK(p.quiet(r + to_end + 5 * kMs) == 0ns);
}

TEST_CASE("a device clock faster than the host's (a capture sent at 10x) gets no pause") {
  ReadPacer p(kPeriod);
  const std::int64_t r = feed(p, 1'000 * kMs, 5'000 * kMs, 1'000 * kMs + 3'000 * kMs, 0.1);
  CHECK(p.quiet(r) == 0ns);
}

TEST_CASE("a device clock slower than the host's by more than 1 % gets no pause") {
  ReadPacer p(kPeriod);
  const std::int64_t r = feed(p, 1'000 * kMs, 5'000 * kMs, 1'000 * kMs + 301 * kMs, 1.05);
  CHECK(p.quiet(r) == 0ns);
}

TEST_CASE("a datagram that came late does not move the next one's due time") {
  ReadPacer p(kPeriod);
  const std::int64_t t_end = 1'000 * kMs + 302 * kMs;
  const std::int64_t r = feed(p, 1'000 * kMs, 5'000 * kMs, t_end);
  const std::int64_t newest_t = t_end - (t_end - 1'000 * kMs) % 400'000;
  const std::int64_t lag = r - newest_t;
  const std::int64_t scan_end = (newest_t / kPeriod + 1) * kPeriod;
  // The next datagram 3 ms late (the device or the network held it).
  const std::int64_t late = newest_t + 400'000 + lag + 3 * kMs;
  p.observe(late, newest_t + 400'000);
  CHECK(p.quiet(late).count() == scan_end + lag - late - kMargin);
}

TEST_CASE("a new sensor clock starts the rate's measure again") {
  ReadPacer p(kPeriod);
  const std::int64_t r = feed(p, 1'000 * kMs, 5'000 * kMs, 1'000 * kMs + 300 * kMs);
  REQUIRE(p.quiet(r) > 0ns);
  p.observe(r + kMs, 20 * kMs);  // the device restarted: its clock back near zero
  CHECK(p.quiet(r + kMs) == 0ns);
}

TEST_CASE("a late packet's older point changes nothing") {
  ReadPacer p(kPeriod);
  const std::int64_t t_end = 1'000 * kMs + 302 * kMs;
  const std::int64_t r = feed(p, 1'000 * kMs, 5'000 * kMs, t_end);
  const auto before = p.quiet(r + kMs);
  REQUIRE(before > 0ns);
  p.observe(r + kMs, t_end - 5 * kMs);  // a packet 5 ms late, reordered on the way
  CHECK(p.quiet(r + kMs) == before);
}

TEST_CASE("a datagram without a new point changes nothing") {
  ReadPacer p(kPeriod);
  const std::int64_t t_end = 1'000 * kMs + 302 * kMs;
  const std::int64_t r = feed(p, 1'000 * kMs, 5'000 * kMs, t_end);
  const auto before = p.quiet(r + kMs);
  const std::int64_t newest_t = t_end - (t_end - 1'000 * kMs) % 400'000;
  p.observe(r + kMs, newest_t);  // an IMU packet: the newest point is the same
  CHECK(p.quiet(r + kMs) == before);
  p.observe(r + kMs, 0);  // nothing pushed yet
  CHECK(p.quiet(r + kMs) == before);
}
