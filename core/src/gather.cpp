#include "uavtrack/core/gather.hpp"

#include <algorithm>

namespace uavtrack::core {

WeightedMean gather(const ScanWindow& window, const GatherQuery& q, const WeightingConfig& w) {
  WeightedMean mean(q.centre);
  const int n = std::min(q.scans, window.size());
  for (int age = 0; age < n; ++age) {
    const ScanWindow::Entry& e = window.at_age(age);
    const double scan_age_s = to_seconds(q.t_scan - e.t_ns);
    const Eigen::Vector3d centre =
        q.motion_compensated ? Eigen::Vector3d(q.centre - scan_age_s * q.velocity) : q.centre;
    e.grid.for_each_within(centre, q.radius_m, [&](const Point& p) {
      const double age_s = to_seconds(q.t_scan - p.t_ns);
      mean.add(p, decay_weight(w, age_s, q.horizon_s), age_s);
    });
  }
  return mean;
}

}  // namespace uavtrack::core
