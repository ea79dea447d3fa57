#include "uavtrack/driver/timestamp.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cstdint>
#include <ctime>
#include <random>

using namespace uavtrack::driver;

namespace {
constexpr std::int64_t kNsPerSecond = 1'000'000'000;

std::array<std::uint8_t, 8> u64_bytes(std::uint64_t v) {
  std::array<std::uint8_t, 8> b{};
  for (std::size_t i = 0; i < 8; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
  return b;
}

std::array<std::uint8_t, 8> utc_bytes(std::uint8_t y, std::uint8_t mo, std::uint8_t d,
                                      std::uint8_t h, std::uint32_t us) {
  return {y,
          mo,
          d,
          h,
          static_cast<std::uint8_t>(us),
          static_cast<std::uint8_t>(us >> 8),
          static_cast<std::uint8_t>(us >> 16),
          static_cast<std::uint8_t>(us >> 24)};
}
}  // namespace

TEST_CASE("types 0, 1 and 4 are little-endian nanoseconds", "[driver][timestamp]") {
  const auto b = u64_bytes(0x0102030405060708ULL);
  for (TimestampType t : {TimestampType::none, TimestampType::ptp, TimestampType::pps}) {
    CAPTURE(static_cast<int>(t));
    const auto ns = decode_timestamp(t, b);
    REQUIRE(ns);
    CHECK(*ns == 0x0102030405060708LL);
  }
  CHECK(*decode_timestamp(TimestampType::pps, u64_bytes(999'999'999)) == 999'999'999);
  CHECK(*decode_timestamp(TimestampType::none, u64_bytes(0)) == 0);
}

TEST_CASE("raw times too large for int64 arithmetic are rejected", "[driver][timestamp]") {
  CHECK(decode_timestamp(TimestampType::none, u64_bytes(0xFFFFFFFFFFFFFFFFULL)).error() ==
        DecodeError::bad_timestamp);
  CHECK(decode_timestamp(TimestampType::ptp, u64_bytes(0x8000000000000000ULL)).error() ==
        DecodeError::bad_timestamp);
}

TEST_CASE("type 3 is UTC: calendar hour plus microseconds", "[driver][timestamp]") {
  // 2000-01-01 00:00:00 UTC.
  CHECK(*decode_timestamp(TimestampType::gps_utc, utc_bytes(0, 1, 1, 0, 0)) ==
        946684800LL * kNsPerSecond);
  // 2021-09-15 13:00:00 UTC + 1.234567 s.
  CHECK(*decode_timestamp(TimestampType::gps_utc, utc_bytes(21, 9, 15, 13, 1'234'567U)) ==
        1631710800LL * kNsPerSecond + 1'234'567'000LL);
  // Last microsecond of a leap day: 2024-02-29 23:59:59.999999.
  CHECK(*decode_timestamp(TimestampType::gps_utc, utc_bytes(24, 2, 29, 23, 3'599'999'999U)) ==
        1709247600LL * kNsPerSecond + 3'599'999'999'000LL);
}

TEST_CASE("invalid UTC fields are rejected", "[driver][timestamp]") {
  auto bad = [](std::uint8_t y, std::uint8_t mo, std::uint8_t d, std::uint8_t h, std::uint32_t us) {
    CAPTURE(y, mo, d, h, us);
    CHECK(decode_timestamp(TimestampType::gps_utc, utc_bytes(y, mo, d, h, us)).error() ==
          DecodeError::bad_timestamp);
  };
  bad(24, 0, 1, 0, 0);    // month 0
  bad(24, 13, 1, 0, 0);   // month 13
  bad(24, 1, 0, 0, 0);    // day 0
  bad(24, 1, 32, 0, 0);   // January 32
  bad(24, 4, 31, 0, 0);   // April 31
  bad(23, 2, 29, 0, 0);   // 2023 is not a leap year
  bad(100, 2, 29, 0, 0);  // nor is 2100
  bad(24, 1, 1, 24, 0);   // hour 24
  bad(24, 1, 1, 0, kUsPerHour);
  CHECK(decode_timestamp(TimestampType::gps_utc, utc_bytes(0, 2, 29, 0, 0)).has_value());  // 2000
}

TEST_CASE("reserved and unknown timestamp types are rejected", "[driver][timestamp]") {
  const auto b = u64_bytes(1);
  CHECK(decode_timestamp(TimestampType::reserved, b).error() ==
        DecodeError::unknown_timestamp_type);
  CHECK(decode_timestamp(static_cast<TimestampType>(5), b).error() ==
        DecodeError::unknown_timestamp_type);
  CHECK(decode_timestamp(static_cast<TimestampType>(255), b).error() ==
        DecodeError::unknown_timestamp_type);
}

TEST_CASE("days_from_civil agrees with the C library's timegm", "[driver][timestamp]") {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> year(1970, 2400);
  std::uniform_int_distribution<int> month(1, 12);
  for (int i = 0; i < 5000; ++i) {
    const int y = year(rng);
    const int m = month(rng);
    const int d = std::uniform_int_distribution<int>(
        1, static_cast<int>(days_in_month(y, static_cast<unsigned>(m))))(rng);
    std::tm tm{};
    tm.tm_year = y - 1900;
    tm.tm_mon = m - 1;
    tm.tm_mday = d;
    CAPTURE(y, m, d);
    CHECK(days_from_civil(y, static_cast<unsigned>(m), static_cast<unsigned>(d)) * 86400 ==
          static_cast<std::int64_t>(timegm(&tm)));
  }
}

TEST_CASE("civil_from_days inverts days_from_civil", "[driver][timestamp]") {
  for (std::int64_t days = -800'000; days <= 800'000; days += 97) {
    const CivilDate c = civil_from_days(days);
    CAPTURE(days);
    REQUIRE(c.month >= 1);
    REQUIRE(c.month <= 12);
    REQUIRE(c.day >= 1);
    REQUIRE(c.day <= days_in_month(c.year, c.month));
    REQUIRE(days_from_civil(c.year, c.month, c.day) == days);
  }
  CHECK(civil_from_days(0) == CivilDate{1970, 1, 1});
  CHECK(civil_from_days(19782) == CivilDate{2024, 2, 29});
}

TEST_CASE("every timestamp type round-trips through encode", "[driver][timestamp]") {
  for (TimestampType t : {TimestampType::none, TimestampType::ptp, TimestampType::pps}) {
    const auto b = encode_timestamp(t, 123'456'789'012LL);
    REQUIRE(b);
    CHECK(*b == u64_bytes(123'456'789'012ULL));
    CHECK(*decode_timestamp(t, *b) == 123'456'789'012LL);
  }
  const std::int64_t utc_ns = 1631710800LL * kNsPerSecond + 1'234'567'000LL;
  const auto b = encode_timestamp(TimestampType::gps_utc, utc_ns);
  REQUIRE(b);
  CHECK(*b == utc_bytes(21, 9, 15, 13, 1'234'567U));
  CHECK(*decode_timestamp(TimestampType::gps_utc, *b) == utc_ns);
  // UTC carries microseconds: finer parts are floored.
  CHECK(*decode_timestamp(TimestampType::gps_utc,
                          *encode_timestamp(TimestampType::gps_utc, utc_ns + 999)) == utc_ns);
}

TEST_CASE("times outside a type's range are refused", "[driver][timestamp]") {
  CHECK(encode_timestamp(TimestampType::none, -1).error() == EncodeError::bad_time);
  CHECK(encode_timestamp(TimestampType::reserved, 0).error() == EncodeError::bad_time);
  CHECK(encode_timestamp(TimestampType::gps_utc, 946684800LL * kNsPerSecond - 1).error() ==
        EncodeError::bad_time);  // 1999
  const std::int64_t year_2256 = days_from_civil(2256, 1, 1) * 86400 * kNsPerSecond;
  CHECK(encode_timestamp(TimestampType::gps_utc, year_2256).error() == EncodeError::bad_time);
  CHECK(encode_timestamp(TimestampType::gps_utc, year_2256 - 1).has_value());
}

TEST_CASE("unix_ns_to_utc and utc_to_unix_ns are inverse on whole microseconds",
          "[driver][timestamp]") {
  std::mt19937_64 rng(5);
  const std::int64_t lo = days_from_civil(2000, 1, 1) * 86400 * 1'000'000LL;
  const std::int64_t hi = days_from_civil(2255, 12, 31) * 86400 * 1'000'000LL;
  std::uniform_int_distribution<std::int64_t> us(lo, hi);
  for (int i = 0; i < 5000; ++i) {
    const std::int64_t ns = us(rng) * 1000;
    const auto utc = unix_ns_to_utc(ns);
    REQUIRE(utc);
    CHECK(*utc_to_unix_ns(*utc) == ns);
  }
}
