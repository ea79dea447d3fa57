#include "uavtrack/driver/timestamp.hpp"

#include "uavtrack/driver/byte_io.hpp"
#include "uavtrack/driver/protocol_constants.hpp"

namespace uavtrack::driver {

namespace {
constexpr std::int64_t kNsPerUs = 1'000;
constexpr std::int64_t kNsPerHour = 3'600LL * 1'000'000'000LL;
constexpr std::int64_t kNsPerDay = 24 * kNsPerHour;
constexpr std::int64_t kFirstYear = 2000;
constexpr std::int64_t kLastYear = 2000 + 255;

// A few known dates, so that a slip in the calendar arithmetic fails the build.
static_assert(days_from_civil(1970, 1, 1) == 0);
static_assert(days_from_civil(2000, 3, 1) == 11017);
static_assert(civil_from_days(11017) == CivilDate{2000, 3, 1});
static_assert(days_from_civil(1969, 12, 31) == -1);
}  // namespace

Result<std::int64_t> utc_to_unix_ns(const UtcTime& utc) {
  const std::int64_t year = kFirstYear + utc.year;
  if (utc.month < 1 || utc.month > 12) return DecodeError::bad_value;
  if (utc.day < 1 || utc.day > days_in_month(year, utc.month)) return DecodeError::bad_value;
  if (utc.hour > 23 || utc.us_in_hour >= kUsPerHour) return DecodeError::bad_value;
  const std::int64_t days = days_from_civil(year, utc.month, utc.day);
  return days * kNsPerDay + utc.hour * kNsPerHour +
         static_cast<std::int64_t>(utc.us_in_hour) * kNsPerUs;
}

Result<UtcTime, EncodeError> unix_ns_to_utc(std::int64_t unix_ns) {
  if (unix_ns < 0) return EncodeError::bad_time;
  const std::int64_t days = unix_ns / kNsPerDay;
  const std::int64_t ns_in_day = unix_ns % kNsPerDay;
  const CivilDate date = civil_from_days(days);
  if (date.year < kFirstYear || date.year > kLastYear) return EncodeError::bad_time;
  UtcTime utc;
  utc.year = static_cast<std::uint8_t>(date.year - kFirstYear);
  utc.month = static_cast<std::uint8_t>(date.month);
  utc.day = static_cast<std::uint8_t>(date.day);
  utc.hour = static_cast<std::uint8_t>(ns_in_day / kNsPerHour);
  utc.us_in_hour = static_cast<std::uint32_t>((ns_in_day % kNsPerHour) / kNsPerUs);
  return utc;
}

Result<std::int64_t> decode_timestamp(TimestampType type, std::span<const std::uint8_t, 8> bytes) {
  switch (type) {
    case TimestampType::none:
    case TimestampType::ptp:
    case TimestampType::pps: {
      const auto raw = load_le<std::uint64_t>(bytes.data());
      if (raw > unconfirmed::kMaxRawTimestampNs) return DecodeError::bad_timestamp;
      return static_cast<std::int64_t>(raw);
    }
    case TimestampType::gps_utc: {
      const UtcTime utc{bytes[0], bytes[1], bytes[2], bytes[3],
                        load_le<std::uint32_t>(bytes.data() + 4)};
      auto ns = utc_to_unix_ns(utc);
      if (!ns) return DecodeError::bad_timestamp;
      return ns;
    }
    case TimestampType::reserved:
      break;
  }
  return DecodeError::unknown_timestamp_type;
}

Result<std::array<std::uint8_t, 8>, EncodeError> encode_timestamp(TimestampType type,
                                                                  std::int64_t ns) {
  std::array<std::uint8_t, 8> out{};
  switch (type) {
    case TimestampType::none:
    case TimestampType::ptp:
    case TimestampType::pps:
      if (ns < 0 || static_cast<std::uint64_t>(ns) > unconfirmed::kMaxRawTimestampNs) {
        return EncodeError::bad_time;
      }
      store_le<std::uint64_t>(out.data(), static_cast<std::uint64_t>(ns));
      return out;
    case TimestampType::gps_utc: {
      auto utc = unix_ns_to_utc(ns);
      if (!utc) return utc.error();
      out[0] = utc->year;
      out[1] = utc->month;
      out[2] = utc->day;
      out[3] = utc->hour;
      store_le<std::uint32_t>(out.data() + 4, utc->us_in_hour);
      return out;
    }
    case TimestampType::reserved:
      break;
  }
  return EncodeError::bad_time;
}

}  // namespace uavtrack::driver
