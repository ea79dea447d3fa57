#include "uavtrack/driver/status_code.hpp"

namespace uavtrack::driver {

namespace {

struct BitField {
  unsigned shift;
  unsigned width;
  [[nodiscard]] constexpr std::uint32_t mask() const { return ((1U << width) - 1U) << shift; }
  [[nodiscard]] constexpr std::uint32_t get(std::uint32_t word) const {
    return (word & mask()) >> shift;
  }
  [[nodiscard]] constexpr std::uint32_t put(std::uint32_t value) const {
    return (value << shift) & mask();
  }
};

constexpr BitField kTemp{0, 2};
constexpr BitField kVolt{2, 2};
constexpr BitField kMotor{4, 2};
constexpr BitField kDirty{6, 2};
constexpr BitField kFirmware{8, 1};
constexpr BitField kPps{9, 1};
constexpr BitField kDevice{10, 1};
constexpr BitField kFan{11, 1};
constexpr BitField kSelfHeating{12, 1};
constexpr BitField kPtp{13, 1};
constexpr BitField kTimeSync{14, 3};
constexpr BitField kReserved{17, 13};
constexpr BitField kSystem{30, 2};

static_assert(kTimeSync.mask() == 0x0001C000U);
static_assert(kSystem.mask() == 0xC0000000U);
static_assert((kTemp.mask() | kVolt.mask() | kMotor.mask() | kDirty.mask() | kFirmware.mask() |
               kPps.mask() | kDevice.mask() | kFan.mask() | kSelfHeating.mask() | kPtp.mask() |
               kTimeSync.mask() | kReserved.mask() | kSystem.mask()) == 0xFFFFFFFFU);

}  // namespace

StatusCode decode_status_code(std::uint32_t word) {
  StatusCode s;
  s.temp_status = static_cast<std::uint8_t>(kTemp.get(word));
  s.volt_status = static_cast<std::uint8_t>(kVolt.get(word));
  s.motor_status = static_cast<std::uint8_t>(kMotor.get(word));
  s.dirty_warn = static_cast<std::uint8_t>(kDirty.get(word));
  s.firmware_err = kFirmware.get(word) != 0;
  s.pps_status = kPps.get(word) != 0;
  s.device_status = kDevice.get(word) != 0;
  s.fan_status = kFan.get(word) != 0;
  s.self_heating = kSelfHeating.get(word) != 0;
  s.ptp_status = kPtp.get(word) != 0;
  s.time_sync_status = static_cast<TimeSyncStatus>(kTimeSync.get(word));
  s.reserved = static_cast<std::uint16_t>(kReserved.get(word));
  s.system_status = static_cast<SystemStatus>(kSystem.get(word));
  return s;
}

std::uint32_t encode_status_code(const StatusCode& s) {
  return kTemp.put(s.temp_status) | kVolt.put(s.volt_status) | kMotor.put(s.motor_status) |
         kDirty.put(s.dirty_warn) | kFirmware.put(s.firmware_err ? 1U : 0U) |
         kPps.put(s.pps_status ? 1U : 0U) | kDevice.put(s.device_status ? 1U : 0U) |
         kFan.put(s.fan_status ? 1U : 0U) | kSelfHeating.put(s.self_heating ? 1U : 0U) |
         kPtp.put(s.ptp_status ? 1U : 0U) |
         kTimeSync.put(static_cast<std::uint32_t>(s.time_sync_status)) | kReserved.put(s.reserved) |
         kSystem.put(static_cast<std::uint32_t>(s.system_status));
}

}  // namespace uavtrack::driver
