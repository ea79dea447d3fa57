#pragma once
// The 8-byte timestamp of data packets, and UTC calendar times (timestamp type 3 and the
// UTC-sync command). Every type decodes to int64 nanoseconds.

#include <array>
#include <cstdint>
#include <span>

#include "uavtrack/driver/result.hpp"

namespace uavtrack::driver {

// Data-packet byte 8.
enum class TimestampType : std::uint8_t {
  none = 0,      // no sync: ns since power-on
  ptp = 1,       // IEEE 1588v2: ns in the PTP timescale
  reserved = 2,  // not decodable
  gps_utc = 3,   // PPS + GPRMC: UTC calendar hour plus microseconds (UtcTime)
  pps = 4,       // PPS only: ns since the last PPS edge; the host supplies the seconds
};

// UTC as the protocol carries it: calendar hour plus microseconds into that hour.
struct UtcTime {
  std::uint8_t year = 0;         // years since 2000
  std::uint8_t month = 1;        // 1..12
  std::uint8_t day = 1;          // 1..days in month
  std::uint8_t hour = 0;         // 0..23
  std::uint32_t us_in_hour = 0;  // 0..3'599'999'999
  bool operator==(const UtcTime&) const = default;
};

inline constexpr std::uint32_t kUsPerHour = 3'600'000'000U;

// Days since 1970-01-01 of a proleptic Gregorian date (month 1..12, day 1..31).
constexpr std::int64_t days_from_civil(std::int64_t year, unsigned month, unsigned day) {
  // Count years from March so that the leap day is the last day of the counted year.
  const std::int64_t y = month <= 2 ? year - 1 : year;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t year_of_era = y - era * 400;                               // 0..399
  const unsigned month_from_march = month > 2 ? month - 3 : month + 9;          // 0..11
  const std::int64_t day_of_year = (153 * month_from_march + 2) / 5 + day - 1;  // 0..365
  const std::int64_t day_of_era =
      year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;  // 0..146096
  constexpr std::int64_t kDaysFrom0000_03_01To1970_01_01 = 719468;
  return era * 146097 + day_of_era - kDaysFrom0000_03_01To1970_01_01;
}

struct CivilDate {
  std::int64_t year = 1970;
  unsigned month = 1;
  unsigned day = 1;
  bool operator==(const CivilDate&) const = default;
};

// Inverse of days_from_civil.
constexpr CivilDate civil_from_days(std::int64_t days) {
  const std::int64_t z = days + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t day_of_era = z - era * 146097;  // 0..146096
  const std::int64_t year_of_era =
      (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const std::int64_t day_of_year =
      day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);  // 0..365
  const std::int64_t month_from_march = (5 * day_of_year + 2) / 153;           // 0..11
  const auto day = static_cast<unsigned>(day_of_year - (153 * month_from_march + 2) / 5 + 1);
  const auto month =
      static_cast<unsigned>(month_from_march < 10 ? month_from_march + 3 : month_from_march - 9);
  const std::int64_t year = year_of_era + era * 400 + (month <= 2 ? 1 : 0);
  return {year, month, day};
}

constexpr bool is_leap_year(std::int64_t year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

constexpr unsigned days_in_month(std::int64_t year, unsigned month) {
  constexpr std::array<unsigned, 12> kDays{31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12) return 0;
  return month == 2 && is_leap_year(year) ? 29 : kDays[month - 1];
}

// UTC calendar time to ns since the Unix epoch; bad_value if a field is out of range.
Result<std::int64_t> utc_to_unix_ns(const UtcTime& utc);
// ns since the Unix epoch to UTC (floored to the microsecond); bad_time outside 2000..2255.
Result<UtcTime, EncodeError> unix_ns_to_utc(std::int64_t unix_ns);

// The 8-byte data-packet timestamp of the given type to ns.
// Types 0, 1, 4: uint64 little-endian ns (bad_timestamp if it would not fit comfortably in
// int64). Type 3: UTC, ns since the Unix epoch. Types 2, 5 and above: unknown_timestamp_type.
Result<std::int64_t> decode_timestamp(TimestampType type, std::span<const std::uint8_t, 8> bytes);

// The inverse of decode_timestamp.
Result<std::array<std::uint8_t, 8>, EncodeError> encode_timestamp(TimestampType type,
                                                                  std::int64_t ns);

}  // namespace uavtrack::driver
