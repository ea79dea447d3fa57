#pragma once
// A detector's answer in image space: a rectangle of range-image pixels with a score and class.

#include "uavtrack/detect/pixel_rect.hpp"

namespace uavtrack::detect {

struct Box {
  PixelRect rect;      // pixels of the range image; x right (azimuth), y down (elevation)
  float score = 0.0F;  // [0, 1]; a learned detector's confidence, or the built-in one's
  int class_id = 0;    // the model's class index (the built-in detector uses 0)
};

}  // namespace uavtrack::detect
