#pragma once

#include <limits>

#include "uavtrack/core/point.hpp"

namespace uavtrack::core {

// a - b and a + b in nanoseconds, saturated at the ends of int64: a device's clock or a
// recording's time field may hold anything, and signed overflow must not follow from it.
inline TimeNs saturated_difference(TimeNs a, TimeNs b) {
  TimeNs d = 0;
  if (__builtin_sub_overflow(a, b, &d))
    return a > b ? std::numeric_limits<TimeNs>::max() : std::numeric_limits<TimeNs>::min();
  return d;
}

inline TimeNs saturated_sum(TimeNs a, TimeNs b) {
  TimeNs s = 0;
  if (__builtin_add_overflow(a, b, &s))
    return b > 0 ? std::numeric_limits<TimeNs>::max() : std::numeric_limits<TimeNs>::min();
  return s;
}

}  // namespace uavtrack::core
