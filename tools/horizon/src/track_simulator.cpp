#include "uavtrack/horizon/track_simulator.hpp"

#include <algorithm>
#include <cmath>

namespace uavtrack::horizon {

TrackSimulator::TrackSimulator(const SensorConfig& sensor, const Scene& scene, std::uint64_t seed)
    : sensor_(sensor), scene_(scene), pattern_(sensor.pattern), rng_(seed) {}

core::TimeNs TrackSimulator::record_time_ns(std::int64_t k) const {
  return sensor_.t0_ns + k * sensor_.record_interval_ns;
}

double TrackSimulator::record_time_s(std::int64_t k) const {
  return static_cast<double>(k * sensor_.record_interval_ns) * 1e-9;
}

Firing TrackSimulator::fire(std::int64_t k) {
  const double t = record_time_s(k);
  const int line = static_cast<int>(k % std::max(1, sensor_.pattern.lines));
  Firing f =
      horizon::fire(sensor_.noise, scene_, pattern_.angles(t, line), t, rng_, sensor_.returns);
  f.point.t_ns = record_time_ns(k);
  f.second.t_ns = f.point.t_ns;
  return f;
}

void VisibilityCounter::add(double t_s, const Firing& f) {
  const auto scan = static_cast<std::size_t>(std::max(0.0, std::floor(t_s / kScanS)));
  if (scan >= blocked_.size()) {
    blocked_.resize(scan + 1, 0);
    facts_.uav_points_per_scan.resize(scan + 1, 0);
  }
  ++facts_.firings;
  if (f.point.x != 0.0F || f.point.y != 0.0F || f.point.z != 0.0F) ++facts_.returns;
  if (f.on_uav) ++facts_.uav_points_per_scan[scan];
  if (f.second_on_uav) ++facts_.uav_points_per_scan[scan];
  if (f.uav_blocked) ++blocked_[scan];
}

VisibilityFacts VisibilityCounter::finish() {
  const std::vector<int>& points = facts_.uav_points_per_scan;
  const std::size_t n = points.size();
  for (const int p : points) {
    facts_.uav_points += static_cast<std::uint64_t>(p);
    if (p > 0) ++facts_.scans_with_uav_points;
    facts_.max_uav_points_per_scan = std::max(facts_.max_uav_points_per_scan, p);
  }
  const auto window = static_cast<std::size_t>(kWindowScans);
  // Trailing window sums: scans (i - window, i].
  int in_window = 0, blocked_in_window = 0;
  bool occluded = false;
  std::size_t from = 0, last = 0;
  for (std::size_t i = 0; i < n; ++i) {
    in_window += points[i];
    blocked_in_window += blocked_[i];
    if (i >= window) {
      in_window -= points[i - window];
      blocked_in_window -= blocked_[i - window];
    }
    const double end_s = static_cast<double>(i + 1) * kScanS;
    if (!facts_.first_visible_s && in_window >= kMinPoints && scene_.uav() >= 0) {
      const Body& uav = scene_.bodies()[static_cast<std::size_t>(scene_.uav())];
      if (uav.trajectory.position(end_s).norm() <= kMaxRangeM) facts_.first_visible_s = end_s;
    }
    // Scans whose own beams were blocked, inside a window that is blocked on the whole.
    if (blocked_[i] > 0 && blocked_in_window >= in_window) {
      if (occluded && i - last > window) {
        facts_.occluded.push_back(
            {static_cast<double>(from) * kScanS, static_cast<double>(last + 1) * kScanS});
        occluded = false;
      }
      if (!occluded) from = i;
      occluded = true;
      last = i;
    }
  }
  if (occluded)
    facts_.occluded.push_back(
        {static_cast<double>(from) * kScanS, static_cast<double>(last + 1) * kScanS});
  return facts_;
}

}  // namespace uavtrack::horizon
