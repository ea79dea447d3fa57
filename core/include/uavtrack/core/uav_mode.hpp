#pragma once
// Association of one tracker's gathered points: the group that a UAV of the configured size makes
// near the prediction, rather than the mean of everything in the search region. A UAV-sized
// kernel is moved from the predicted position to the nearest mode of the points (mean shift with
// a flat kernel); the measurement is the weighted mean of the points inside it. Clutter beside
// the UAV (a person, a pole, a wall the static scene has not learnt yet) then pulls the
// measurement only where it falls inside the UAV's own extent.

#include <Eigen/Core>
#include <span>

#include "uavtrack/core/gather.hpp"
#include "uavtrack/core/weighting.hpp"

namespace uavtrack::core {

struct UavModeResult {
  WeightedMean mean;                                 // of the points inside the kernel
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // of the kernel from the query's centre
  int iterations = 0;
  bool started_at_nearest = false;  // nothing inside the kernel at the prediction
};

// points: from gather_points around `centre`. kernel_radius_m: the UAV's half size plus a margin
// for noise.
UavModeResult uav_mode(std::span<const GatheredPoint> points, const Eigen::Vector3d& centre,
                       double kernel_radius_m, int max_iterations = 10);

}  // namespace uavtrack::core
