#pragma once
// The unit that crosses from the ingest thread to the tracker thread: one packet's points.

#include <array>
#include <cstdint>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/packet_layout.hpp"

namespace uavtrack::pipeline {

struct PointBlock {
  std::int64_t arrival_ns = 0;  // host monotonic time the datagram was read (0 in replay)
  std::uint32_t count = 0;
  std::array<core::Point, driver::kMaxPointsPerPacket> points;
};

}  // namespace uavtrack::pipeline
