#pragma once
// Brings a ground-truth trajectory recorded on another clock and in another frame (motion capture:
// world frame, host clock) onto the estimates (sensor frame, sensor clock): a clock offset and a
// rigid world-to-sensor transform, each given or fitted.

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "uavtrack/core/rigid_fit.hpp"
#include "uavtrack/core/trajectory_error.hpp"

namespace uavtrack::core {

// The truth with its times moved by offset_ns (sensor time = truth time + offset) and its
// positions mapped by t.
std::vector<TimedPosition> transform_truth(std::span<const TimedPosition> truth, TimeNs offset_ns,
                                           const RigidTransform& t);

// The rigid fit of the truth (at each estimate's time, with the offset) onto the estimates;
// nothing when fewer than 3 estimates fall inside the truth's span.
std::optional<RigidFit> fit_truth_to_estimates(std::span<const TimedPosition> estimates,
                                               std::span<const TimedPosition> truth,
                                               TimeNs offset_ns);

struct OffsetSearch {
  TimeNs guess_ns = 0;                 // where to search around
  TimeNs half_width_ns = 500'000'000;  // +- this
  TimeNs coarse_step_ns = 10'000'000;
  TimeNs resolution_ns = 100'000;
};

// The offset minimising cost(offset), searched on the grid of `search` and refined by
// golden-section search in the grid cells beside the best grid point; nothing when the cost is
// infinite at every grid point.
std::optional<TimeNs> minimise_over_offset(const std::function<double(TimeNs)>& cost,
                                           const OffsetSearch& search);

// The clock offset minimising the residual of the rigid fit, searched on a grid around the
// guess and refined by golden-section search; nothing when no offset leaves 3 pairs. Along a
// straight line at constant speed an offset and a translation are the same: the minimum is then
// flat and the guess matters.
std::optional<TimeNs> estimate_clock_offset(std::span<const TimedPosition> estimates,
                                            std::span<const TimedPosition> truth,
                                            const OffsetSearch& search);

}  // namespace uavtrack::core
