#pragma once
// The body-centre offsets of a tracker's estimates, fitted against ground truth: the LiDAR sees
// the near side of the UAV, so the estimates lie short of the body centre along the line of sight
// (and, for a UAV with its battery and landing gear below the body, low). Fitted with the clock
// offset between the sensor and the truth, which otherwise shows as an error along the velocity.

#include <optional>
#include <span>

#include "uavtrack/core/trajectory_error.hpp"

namespace uavtrack::core {

struct BodyOffsetFit {
  double radial_m = 0.0;       // along the line of sight from the sensor (the origin), outwards
  double vertical_m = 0.0;     // upwards
  TimeNs time_offset_ns = 0;   // sensor clock - truth clock
  double rmse_before_m = 0.0;  // of the estimates as they are (no offsets, no clock offset)
  double rmse_after_m = 0.0;   // with the three fitted
  std::size_t states = 0;      // estimates used
};

struct BodyOffsetFitConfig {
  double max_time_offset_s = 0.25;  // searched in [-max, max]
  double outlier_m = 0.5;           // estimates farther than this from the truth are left out
};

// Least squares of truth(t - time offset) = estimate(t) + radial u(t) + vertical z, u the unit line
// of sight to the estimate; the clock offset by a search (a grid of 2 ms steps, refined to 0.1 ms:
// minimise_over_offset). Nothing when
// fewer than 10 estimates fall inside the truth's span.
std::optional<BodyOffsetFit> fit_body_offset(std::span<const TimedPosition> estimates,
                                             std::span<const TimedPosition> truth,
                                             const BodyOffsetFitConfig& c = {});

}  // namespace uavtrack::core
