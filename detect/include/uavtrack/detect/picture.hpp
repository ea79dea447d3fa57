#pragma once
// A colour picture for people (a range image with its detections drawn on it): 8 bits per
// channel in blue, green, red order.

#include <cstdint>

#include "uavtrack/detect/raster.hpp"

namespace uavtrack::detect {

struct Bgr {
  std::uint8_t b = 0, g = 0, r = 0;
  friend bool operator==(const Bgr&, const Bgr&) = default;
};
static_assert(sizeof(Bgr) == 3, "a picture's rows are packed BGR bytes");

using Picture = Raster<Bgr>;

}  // namespace uavtrack::detect
