#pragma once
// The 32-bit LiDAR status word: in every data packet, in the heartbeat ACK and in the
// abnormal-status push.

#include <cstdint>

namespace uavtrack::driver {

enum class TimeSyncStatus : std::uint8_t { none = 0, ptp = 1, gps = 2, pps = 3, abnormal = 4 };
enum class SystemStatus : std::uint8_t { normal = 0, warning = 1, error = 2 };

// Field names follow the protocol. Multi-bit fields keep their raw value, so values the
// protocol does not name (e.g. 3 in a two-bit field) survive a decode/encode round trip.
struct StatusCode {
  std::uint8_t temp_status = 0;   // bits 0-1: 0 normal, 1 high/low, 2 extremely high/low
  std::uint8_t volt_status = 0;   // bits 2-3: 0 normal, 1 high, 2 extremely high
  std::uint8_t motor_status = 0;  // bits 4-5: 0 normal, 1 warning, 2 error
  std::uint8_t dirty_warn = 0;    // bits 6-7: 0 clean, 1 dirty or blocked
  bool firmware_err = false;      // bit 8: firmware abnormal, needs an upgrade
  bool pps_status = false;        // bit 9: PPS signal OK
  bool device_status = false;     // bit 10: nearing end of service life
  bool fan_status = false;        // bit 11: fan warning
  bool self_heating = false;      // bit 12: low-temperature self-heating on
  bool ptp_status = false;        // bit 13: 1588 signal OK
  TimeSyncStatus time_sync_status = TimeSyncStatus::none;  // bits 14-16
  std::uint16_t reserved = 0;                              // bits 17-29
  SystemStatus system_status = SystemStatus::normal;       // bits 30-31

  bool operator==(const StatusCode&) const = default;
};

StatusCode decode_status_code(std::uint32_t word);
std::uint32_t encode_status_code(const StatusCode& status);

}  // namespace uavtrack::driver
