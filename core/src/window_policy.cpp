#include "uavtrack/core/window_policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavtrack::core {

ConfigErrors validate(const WindowRange& r, const std::string& prefix, int capacity) {
  ConfigErrors e;
  check_range(e, prefix + ".min_scans", r.min_scans, 1, capacity);
  check_range(e, prefix + ".max_scans", r.max_scans, std::max(1, r.min_scans), capacity);
  return e;
}

ConfigErrors validate(const WindowPolicyConfig& c, const std::string& prefix) {
  ConfigErrors e;
  check_range(e, prefix + ".points_at_4m", c.points_at_4m, 0.01, 1e6);
  check_range(e, prefix + ".min_points", c.min_points, 1.0, 1e4);
  check_range(e, prefix + ".uav_size_m", c.uav_size_m, 0.05, 5.0);
  check_range(e, prefix + ".max_blur_fraction", c.max_blur_fraction, 0.01, 100.0);
  check_range(e, prefix + ".scan_period_s", c.scan_period_s, 1e-4, 1.0);
  return e;
}

double points_at_distance(double points_at_4m, double distance_m) {
  return 16.0 * points_at_4m / (distance_m * distance_m);  // Eq. 5
}

double max_distance(const WindowPolicyConfig& c, const WindowRange& r) {
  return 4.0 * std::sqrt(r.max_scans * c.points_at_4m / c.min_points);  // Eq. 6
}

double distance_window(const WindowRange& r, double distance_m, double d_max) {
  return r.min_scans + (r.max_scans - r.min_scans) * distance_m / d_max;  // Eq. 4
}

double speed_window(const WindowPolicyConfig& c, double speed_mps) {
  if (!(speed_mps > 0.0)) return std::numeric_limits<double>::infinity();
  return c.max_blur_fraction * c.uav_size_m / (speed_mps * c.scan_period_s);
}

double scans_for_min_points(const WindowPolicyConfig& c, double distance_m) {
  const double d = std::max(std::abs(distance_m), 1e-3);
  return std::ceil(c.min_points / points_at_distance(c.points_at_4m, d));
}

int window_length(const WindowPolicyConfig& c, const WindowRange& r, double distance_m,
                  double speed_mps) {
  const double d = std::isfinite(distance_m) ? std::abs(distance_m) : 0.0;
  const double by_distance = distance_window(r, d, max_distance(c, r));
  double i = by_distance;
  if (c.speed_term && std::isfinite(speed_mps)) {
    i = std::min(i, std::floor(speed_window(c, speed_mps)));
    if (c.hold_min_points) i = std::max(i, std::min(by_distance, scans_for_min_points(c, d)));
  }
  if (!std::isfinite(i)) i = r.max_scans;
  return std::clamp(static_cast<int>(std::lround(std::clamp(i, 0.0, 1e6))), r.min_scans,
                    r.max_scans);
}

}  // namespace uavtrack::core
