#pragma once
// One LiDAR return as the tracker sees it.

#include <cstdint>

namespace uavtrack::core {

// Sensor time in integer nanoseconds; never a float (a float holds only 24 bits of mantissa).
using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;

inline constexpr double to_seconds(TimeNs t) { return static_cast<double>(t) * 1e-9; }

struct Point {
  float x = 0.0F;  // metres, sensor frame
  float y = 0.0F;
  float z = 0.0F;
  std::uint8_t reflectivity = 0;
  std::uint8_t tag = 0;  // Livox tag byte: noise flags and return number
  TimeNs t_ns = 0;       // time of this point, sensor clock
};

}  // namespace uavtrack::core
