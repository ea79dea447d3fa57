#pragma once
// A scan handed to the tracker: the points the sensor delivered in one scan period.

#include <span>

#include "uavtrack/core/point.hpp"

namespace uavtrack::core {

struct ScanView {
  TimeNs t_ns = 0;                  // scan time (end of the period), sensor clock
  std::span<const Point> points{};  // may contain NaN and (0,0,0) no-return points
};

}  // namespace uavtrack::core
