#pragma once
// How high a detection flies above the ground seen around it, from the range image's own points:
// a model's box on a box or a person standing on the floor has the size of a UAV, not its height.

#include <optional>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/detect/detection.hpp"
#include "uavtrack/detect/range_image.hpp"

namespace uavtrack::detect {

struct GroundClearanceConfig {
  double min_clearance_m = 0.3;  // lowest point of the detection above the ground (0: no check)
  double search_m = 1.5;         // the ground: the lowest point within this horizontal distance
};
core::ConfigErrors validate(const GroundClearanceConfig& c);

// The detection's bottom (centre minus half its height) above the lowest of the image's points
// within search_m horizontally, leaving out those seen inside the detection's box (its own points,
// and whatever lies behind it). nullopt when no such point lies below the bottom: nothing in view
// under it, so no evidence either way.
std::optional<double> clearance_above_ground(const RangeImage& image, const Detection& d,
                                             double search_m);

// False when the clearance is known and below min_clearance_m.
bool clear_of_ground(const RangeImage& image, const Detection& d, const GroundClearanceConfig& c);

}  // namespace uavtrack::detect
