#include "uavtrack/driver/status_code.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <random>

using namespace uavtrack::driver;

TEST_CASE("all-zero status word is all normal", "[driver][status_code]") {
  const StatusCode s = decode_status_code(0);
  CHECK(s == StatusCode{});
  CHECK(s.system_status == SystemStatus::normal);
  CHECK(s.time_sync_status == TimeSyncStatus::none);
}

TEST_CASE("each field sits at the bits the protocol gives", "[driver][status_code]") {
  CHECK(decode_status_code(0x00000002U).temp_status == 2);
  CHECK(decode_status_code(0x00000004U).volt_status == 1);
  CHECK(decode_status_code(0x00000020U).motor_status == 2);
  CHECK(decode_status_code(0x00000040U).dirty_warn == 1);
  CHECK(decode_status_code(0x00000100U).firmware_err);
  CHECK(decode_status_code(0x00000200U).pps_status);
  CHECK(decode_status_code(0x00000400U).device_status);
  CHECK(decode_status_code(0x00000800U).fan_status);
  CHECK(decode_status_code(0x00001000U).self_heating);
  CHECK(decode_status_code(0x00002000U).ptp_status);
  CHECK(decode_status_code(0x00004000U).time_sync_status == TimeSyncStatus::ptp);
  CHECK(decode_status_code(0x00008000U).time_sync_status == TimeSyncStatus::gps);
  CHECK(decode_status_code(0x0000C000U).time_sync_status == TimeSyncStatus::pps);
  CHECK(decode_status_code(0x00010000U).time_sync_status == TimeSyncStatus::abnormal);
  CHECK(decode_status_code(0x40000000U).system_status == SystemStatus::warning);
  CHECK(decode_status_code(0x80000000U).system_status == SystemStatus::error);
  CHECK(decode_status_code(0x3FFE0000U).reserved == 0x1FFF);
}

TEST_CASE("a single bit touches only its own field", "[driver][status_code]") {
  const StatusCode s = decode_status_code(0x00000800U);  // fan warning
  StatusCode expected;
  expected.fan_status = true;
  CHECK(s == expected);
}

TEST_CASE("a realistic word decodes field by field", "[driver][status_code]") {
  // GPS-synced, PPS OK, motor warning, volt high, system warning.
  const std::uint32_t word = 0x40000000U | 0x00008000U | 0x00000200U | 0x00000010U | 0x00000004U;
  const StatusCode s = decode_status_code(word);
  CHECK(s.temp_status == 0);
  CHECK(s.volt_status == 1);
  CHECK(s.motor_status == 1);
  CHECK(s.dirty_warn == 0);
  CHECK_FALSE(s.firmware_err);
  CHECK(s.pps_status);
  CHECK_FALSE(s.ptp_status);
  CHECK(s.time_sync_status == TimeSyncStatus::gps);
  CHECK(s.system_status == SystemStatus::warning);
  CHECK(encode_status_code(s) == word);
}

TEST_CASE("every word survives decode and encode", "[driver][status_code]") {
  std::mt19937 rng(31);
  for (int i = 0; i < 10000; ++i) {
    const std::uint32_t word = rng();
    CHECK(encode_status_code(decode_status_code(word)) == word);
  }
  CHECK(encode_status_code(decode_status_code(0xFFFFFFFFU)) == 0xFFFFFFFFU);
}
