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
    e.grid().for_each_within(centre, q.radius_m, [&](const Point& p) {
      const double age_s = to_seconds(q.t_scan - p.t_ns);
      mean.add(p, decay_weight(w, age_s, q.horizon_s), age_s);
    });
  }
  return mean;
}

void gather_points(const ScanWindow& window, const GatherQuery& q, const WeightingConfig& w,
                   std::vector<GatheredPoint>& out) {
  out.clear();
  const int n = std::min(q.scans, window.size());
  for (int age = 0; age < n; ++age) {
    const ScanWindow::Entry& e = window.at_age(age);
    const double scan_age_s = to_seconds(q.t_scan - e.t_ns);
    const Eigen::Vector3d shift =
        q.motion_compensated ? Eigen::Vector3d(scan_age_s * q.velocity) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d centre = q.centre - shift;
    e.grid().for_each_within(centre, q.radius_m, [&](const Point& p) {
      const double age_s = to_seconds(q.t_scan - p.t_ns);
      const double weight = decay_weight(w, age_s, q.horizon_s);
      if (!(weight > 0.0)) return;
      GatheredPoint g;
      g.offset = Eigen::Vector3f(static_cast<float>(p.x - centre.x()),
                                 static_cast<float>(p.y - centre.y()),
                                 static_cast<float>(p.z - centre.z()));
      g.point = p;
      g.weight = static_cast<float>(weight);
      g.age_s = static_cast<float>(age_s);
      out.push_back(g);
    });
  }
}

}  // namespace uavtrack::core
