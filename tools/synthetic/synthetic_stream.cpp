#include "synthetic_stream.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavtrack::synthetic {

core::DualTrackerConfig tracker_config_for(const StreamConfig& stream,
                                           core::DualTrackerConfig base) {
  base.window_policy.points_at_4m = stream.points_at_4m;
  base.body_offset_m = 0.0;
  return base;
}

Trajectory circle(const Eigen::Vector3d& centre, double radius_m, double speed_mps) {
  const double w = speed_mps / radius_m;
  return [=](double t) {
    return Eigen::Vector3d(centre.x() + radius_m * std::cos(w * t),
                           centre.y() + radius_m * std::sin(w * t), centre.z());
  };
}

Trajectory straight(const Eigen::Vector3d& start, const Eigen::Vector3d& velocity) {
  return [=](double t) { return Eigen::Vector3d(start + t * velocity); };
}

SyntheticStream::SyntheticStream(StreamConfig config, Trajectory trajectory)
    : c_(std::move(config)), trajectory_(std::move(trajectory)), rng_(c_.seed) {}

bool SyntheticStream::hidden(double t_s) const {
  for (const auto& [from, to] : c_.hidden) {
    if (t_s >= from && t_s < to) return true;
  }
  return false;
}

std::span<const core::Point> SyntheticStream::next_scan() {
  using core::Point;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, c_.noise_m);
  const auto period_ns = static_cast<core::TimeNs>(std::llround(c_.scan_period_s * 1e9));
  const core::TimeNs begin = c_.t0_ns + index_ * period_ns;
  ++index_;
  scan_t_ns_ = begin + period_ns;
  points_.clear();
  // Times: random within the scan, or (slotted) distinct firing slots taken in random order.
  if (c_.slotted) {
    slot_order_.resize(static_cast<std::size_t>(c_.slots));
    for (int i = 0; i < c_.slots; ++i) slot_order_[static_cast<std::size_t>(i)] = i;
    std::shuffle(slot_order_.begin(), slot_order_.end(), rng_);
  }
  std::size_t next_slot = 0;
  const auto slot_time = [&](int slot) {
    return begin + static_cast<core::TimeNs>(slot) * period_ns / c_.slots;
  };
  const auto stamp = [&] {
    if (c_.slotted) {
      return next_slot < slot_order_.size() ? slot_time(slot_order_[next_slot++])
                                            : core::TimeNs{-1};
    }
    return begin + static_cast<core::TimeNs>(unit(rng_) * static_cast<double>(period_ns));
  };
  const auto push = [&](const Eigen::Vector3d& p, core::TimeNs t) {
    if (t < 0) return;  // slotted: no slot left in this scan
    points_.push_back(Point{static_cast<float>(p.x()), static_cast<float>(p.y()),
                            static_cast<float>(p.z()), 50, 0x10, t});
  };

  // UAV: a flat disc (a quadrotor's rotor plane) of diameter uav_size and a quarter of that thick,
  // each point placed where the UAV was at that point's own time.
  const double d = trajectory_(seconds(scan_t_ns_)).norm();
  const double expected = 16.0 * c_.points_at_4m / std::max(1.0, d * d);
  std::poisson_distribution<int> count(expected);
  uav_points_ = 0;
  const int n_uav = count(rng_);
  for (int i = 0; i < n_uav; ++i) {
    const core::TimeNs t = stamp();
    if (t < 0) break;
    if (hidden(seconds(t))) continue;
    const double r = 0.5 * c_.uav_size_m * std::sqrt(unit(rng_));
    const double a = 2.0 * 3.141592653589793 * unit(rng_);
    const Eigen::Vector3d offset(r * std::cos(a), r * std::sin(a),
                                 0.25 * c_.uav_size_m * (unit(rng_) - 0.5));
    const Eigen::Vector3d n(noise(rng_), noise(rng_), noise(rng_));
    push(trajectory_(seconds(t)) + offset + n, t);
    ++uav_points_;
  }
  // Clutter blobs near the path.
  for (const Eigen::Vector3d& c : c_.clutter) {
    for (int i = 0; i < c_.clutter_points; ++i) {
      const Eigen::Vector3d offset(unit(rng_) - 0.5, unit(rng_) - 0.5, unit(rng_) - 0.5);
      push(c + 2.0 * c_.clutter_radius_m * offset, stamp());
    }
  }
  // Background: a ground plane 1.5 m below the sensor and a wall 45 m ahead.
  for (int i = 0; i < c_.background_points; ++i) {
    const core::TimeNs t = stamp();
    if (t < 0) break;
    if (unit(rng_) < c_.invalid_fraction) {
      const float nan = std::numeric_limits<float>::quiet_NaN();
      points_.push_back(unit(rng_) < 0.5 ? Point{nan, 0.0F, 0.0F, 0, 0, t}
                                         : Point{0, 0, 0, 0, 0, t});
      continue;
    }
    if (i % 2 == 0) {
      push({2.0 + 38.0 * unit(rng_), -20.0 + 40.0 * unit(rng_), -1.5 + noise(rng_)}, t);
    } else {
      push({45.0 + noise(rng_), -30.0 + 60.0 * unit(rng_), -1.5 + 12.0 * unit(rng_)}, t);
    }
  }
  if (c_.slotted) {
    for (; next_slot < slot_order_.size(); ++next_slot)  // nothing returned in these slots
      points_.push_back(Point{0.0F, 0.0F, 0.0F, 0, 0, slot_time(slot_order_[next_slot])});
    std::sort(points_.begin(), points_.end(),
              [](const Point& a, const Point& b) { return a.t_ns < b.t_ns; });
  }
  return points_;
}

}  // namespace uavtrack::synthetic
