#pragma once
// Gathering step of one tracker: the points of its window near the predicted track, weighted by
// age.

#include <Eigen/Core>
#include <vector>

#include "uavtrack/core/scan_window.hpp"
#include "uavtrack/core/weighting.hpp"

namespace uavtrack::core {

struct GatherQuery {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();    // predicted position at t_scan
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // predicted velocity
  bool motion_compensated = true;  // centre each older scan where the track was at its time
  double radius_m = 0.2;
  int scans = 1;  // the newest `scans` scans of the window
  TimeNs t_scan = 0;
  double horizon_s = 0.01;  // span of the window, for linear decay
};

// The paper's measurement: the weighted mean of every point in the search region.
WeightedMean gather(const ScanWindow& window, const GatherQuery& q, const WeightingConfig& w);

// One point of the search region, kept for the association that chooses among them.
struct GatheredPoint {
  Eigen::Vector3f offset;  // from the query's centre, moved along the predicted velocity to t_scan
  Point point;
  float weight = 1.0F;  // decay weight
  float age_s = 0.0F;
};

// The points of the search region, into out (cleared first; its memory is reused).
void gather_points(const ScanWindow& window, const GatherQuery& q, const WeightingConfig& w,
                   std::vector<GatheredPoint>& out);

}  // namespace uavtrack::core
