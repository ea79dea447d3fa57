#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <vector>

#include "packet_timeline.hpp"

using namespace uavtrack;
using driver::DataType;
using pipeline::PacketTimeline;
using pipeline::TimeVerdict;

namespace {

constexpr DataType kType = DataType::extended_cartesian;  // 96 records of 4,167 ns
constexpr std::int64_t kSpan = 96 * 4167;
constexpr std::int64_t kT0 = 5'000'000'000;

TimeVerdict judge(PacketTimeline& t, std::int64_t k, DataType type = kType) {
  return t.judge(type, kT0 + k * kSpan, 96);
}

// A timeline that has taken packets 0..3 as its stream.
PacketTimeline started() {
  PacketTimeline t;
  for (int k = 0; k < 4; ++k) judge(t, k);
  REQUIRE(t.counters().in_sequence == 1);
  return t;
}

}  // namespace

TEST_CASE("a stream's first packets are taken once four of them agree") {
  PacketTimeline t;
  CHECK(judge(t, 0) == TimeVerdict::unconfirmed);
  CHECK(judge(t, 1) == TimeVerdict::unconfirmed);
  CHECK(judge(t, 2) == TimeVerdict::unconfirmed);
  CHECK(judge(t, 3) == TimeVerdict::in_sequence);
  CHECK(judge(t, 4) == TimeVerdict::in_sequence);
  const auto& c = t.counters();
  CHECK(c.unconfirmed == 3);
  CHECK(c.in_sequence == 2);
  CHECK(c.restarts == 0);
  CHECK(c.lost == 0);
}

TEST_CASE("a duplicate while the stream's clock is confirmed is a duplicate") {
  PacketTimeline t;
  CHECK(judge(t, 0) == TimeVerdict::unconfirmed);
  CHECK(judge(t, 0) == TimeVerdict::duplicate);
  CHECK(judge(t, 1) == TimeVerdict::unconfirmed);
  CHECK(judge(t, 2) == TimeVerdict::unconfirmed);
  CHECK(judge(t, 3) == TimeVerdict::in_sequence);
  CHECK(t.counters().duplicate == 1);
  CHECK(t.counters().unconfirmed == 3);
}

TEST_CASE("a lone first packet with a wild time never starts the stream") {
  PacketTimeline t;
  CHECK(t.judge(kType, 100'000'000'000'000, 96) == TimeVerdict::unconfirmed);
  for (int k = 0; k < 3; ++k) CHECK(judge(t, k) == TimeVerdict::unconfirmed);
  CHECK(judge(t, 3) == TimeVerdict::in_sequence);
  CHECK(judge(t, 4) == TimeVerdict::in_sequence);
}

TEST_CASE("a gap is lost packets until late ones fill it, and duplicates are dropped") {
  PacketTimeline t = started();
  CHECK(judge(t, 7) == TimeVerdict::in_sequence);  // 4, 5, 6 missing
  CHECK(t.counters().gaps == 1);
  CHECK(t.counters().lost == 3);
  CHECK(judge(t, 5) == TimeVerdict::late);
  CHECK(t.counters().lost == 2);
  CHECK(t.counters().late == 1);
  CHECK(judge(t, 5) == TimeVerdict::duplicate);  // of the late one
  CHECK(judge(t, 7) == TimeVerdict::duplicate);  // of the newest
  CHECK(judge(t, 8) == TimeVerdict::in_sequence);
  CHECK(t.counters().lost == 2);
  CHECK(t.counters().duplicate == 2);
}

TEST_CASE("a partial packet moves the expected time by its own records") {
  PacketTimeline t = started();
  CHECK(t.judge(kType, kT0 + 4 * kSpan, 40) == TimeVerdict::in_sequence);
  CHECK(t.judge(kType, kT0 + 4 * kSpan + 40 * 4167, 96) == TimeVerdict::in_sequence);
  CHECK(t.counters().gaps == 0);
}

TEST_CASE("one packet far ahead, far behind or wild is dropped and the stream goes on") {
  PacketTimeline t = started();
  CHECK(t.judge(kType, kT0 + 4 * kSpan + 500'000'000, 96) == TimeVerdict::future);
  CHECK(judge(t, 4) == TimeVerdict::in_sequence);
  CHECK(t.judge(kType, kT0 + 5 * kSpan - 2'000'000'000, 96) == TimeVerdict::past);
  CHECK(judge(t, 5) == TimeVerdict::in_sequence);
  CHECK(t.judge(kType, 0x7FFF'FFFF'0000'0000LL, 96) == TimeVerdict::future);
  CHECK(t.judge(kType, 0, 96) == TimeVerdict::past);
  CHECK(judge(t, 6) == TimeVerdict::in_sequence);
  const auto& c = t.counters();
  CHECK(c.future == 2);
  CHECK(c.past == 2);
  CHECK(c.restarts == 0);
  CHECK(c.gaps == 0);
  CHECK(c.lost == 0);
}

TEST_CASE("a packet that took the place of a lost one is not counted lost") {
  PacketTimeline t = started();
  // Packet 4 arrives with a corrupted time, packet 5 is the next the stream accepts.
  CHECK(t.judge(kType, kT0 + 4 * kSpan + 16'777'216 * 64, 96) == TimeVerdict::future);
  CHECK(judge(t, 5) == TimeVerdict::in_sequence);
  // Packet 6 could not be decoded at all.
  t.note_refused();
  CHECK(judge(t, 7) == TimeVerdict::in_sequence);
  CHECK(t.counters().gaps == 2);
  CHECK(t.counters().lost == 0);
  // Packet 8 really lost.
  CHECK(judge(t, 9) == TimeVerdict::in_sequence);
  CHECK(t.counters().lost == 1);
}

TEST_CASE("a restarted clock is taken after four consistent packets") {
  PacketTimeline t = started();
  const auto reboot = [&](int k) { return t.judge(kType, 1'000 + k * kSpan, 96); };
  CHECK(reboot(0) == TimeVerdict::past);
  CHECK(reboot(1) == TimeVerdict::past);
  CHECK(reboot(2) == TimeVerdict::past);
  CHECK(t.counters().past == 3);
  CHECK(reboot(3) == TimeVerdict::in_sequence);
  CHECK(reboot(4) == TimeVerdict::in_sequence);
  const auto& c = t.counters();
  CHECK(c.restarts == 1);
  CHECK(c.past == 0);  // they were the new clock's first packets, not outliers
  CHECK(c.unconfirmed == 3 + 3);
  CHECK(c.lost == 0);
  // The old clock is now the outlier.
  CHECK(judge(t, 4) == TimeVerdict::future);
}

TEST_CASE("a silence on the same clock counts the packets not received as lost") {
  PacketTimeline t = started();
  const std::int64_t after = 1500;  // 600 ms later
  for (int k = 0; k < 3; ++k) CHECK(judge(t, 4 + after + k) == TimeVerdict::future);
  CHECK(judge(t, 4 + after + 3) == TimeVerdict::in_sequence);
  CHECK(t.counters().restarts == 1);
  CHECK(t.counters().lost == static_cast<std::uint64_t>(after));
  CHECK(t.counters().future == 0);
}

TEST_CASE("a packet of another data type is an outlier until the stream changes type") {
  PacketTimeline t = started();
  // Dual returns: 48 records of 8,334 ns (the same packet size as type 2).
  constexpr DataType kDual = DataType::dual_extended_cartesian;
  const std::int64_t dual_span = 48 * driver::layout_of(kDual).record_interval_ns;
  CHECK(t.judge(kDual, kT0 + 4 * kSpan, 48) == TimeVerdict::data_type);
  CHECK(judge(t, 4) == TimeVerdict::in_sequence);
  const std::int64_t from = kT0 + 5 * kSpan;
  for (int k = 0; k < 3; ++k)
    CHECK(t.judge(kDual, from + k * dual_span, 48) == TimeVerdict::data_type);
  CHECK(t.judge(kDual, from + 3 * dual_span, 48) == TimeVerdict::in_sequence);
  CHECK(t.counters().data_type == 1);
  CHECK(t.counters().restarts == 1);
  CHECK(judge(t, 6) == TimeVerdict::data_type);
}

TEST_CASE("an outsider's packets interleaved with the stream's do not take it over") {
  PacketTimeline t = started();
  const std::int64_t fake = 90'000'000'000;
  for (int k = 0; k < 50; ++k) {
    CHECK(judge(t, 4 + k) == TimeVerdict::in_sequence);
    // Three consistent fake packets at a time: one fewer than a new timeline needs.
    if (k % 10 == 0)
      for (int j = 0; j < 3; ++j) t.judge(kType, fake + (k + j) * kSpan, 96);
  }
  CHECK(t.counters().restarts == 0);
  CHECK(t.counters().future == 15);
  CHECK(t.counters().lost == 0);
}

TEST_CASE("reordered, duplicated and lost packets are each counted as what they are") {
  // The emulator's fault model: a packet lost, held back and sent after the next, or sent twice.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PacketTimeline t;
  std::uint64_t withheld = 0, duplicated = 0;
  std::vector<std::int64_t> sent;
  std::int64_t held = -1;
  for (std::int64_t k = 0; k < 25'000; ++k) {
    if (k > 10 && u(rng) < 0.02) {
      ++withheld;
      continue;
    }
    if (held < 0 && k > 10 && u(rng) < 0.10) {
      held = k;
      continue;
    }
    sent.push_back(k);
    if (k > 10 && u(rng) < 0.05) {
      sent.push_back(k);
      ++duplicated;
    }
    if (held >= 0) {
      sent.push_back(held);
      held = -1;
    }
  }
  for (const std::int64_t k : sent) {
    const TimeVerdict v = judge(t, k);
    INFO("packet " << k);
    CHECK((pipeline::is_accepted(v) || v == TimeVerdict::duplicate || k < 3));
  }
  const auto& c = t.counters();
  CHECK(c.lost == withheld);
  CHECK(c.duplicate == duplicated);
  CHECK(c.future + c.past + c.data_type == 0);
  CHECK(c.accepted() + c.unconfirmed == sent.size() - duplicated);
}

TEST_CASE("times at the ends of the int64 range do not overflow") {
  PacketTimeline t;
  const std::int64_t top = 0x7FFF'FFFF'0000'0000LL;
  for (int k = 0; k < 4; ++k) t.judge(kType, top + k * kSpan, 96);
  CHECK(t.counters().in_sequence == 1);
  CHECK(t.judge(kType, std::numeric_limits<std::int64_t>::min(), 96) == TimeVerdict::past);
  CHECK(t.judge(kType, top + 4 * kSpan, 96) == TimeVerdict::in_sequence);
}
