#pragma once
// A synthetic point stream for tests and benchmarks: a UAV-sized cluster flying a trajectory among
// background and clutter points, in scans of the Horizon's rate. Not a sensor model (that is the
// simulator's job): points on the UAV follow the paper's point-count model N_d = 16 N_4 / d^2.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "uavtrack/core/dual_tracker.hpp"
#include "uavtrack/core/point.hpp"

namespace uavtrack::synthetic {

using Trajectory = std::function<Eigen::Vector3d(double t_s)>;

// Horizontal circle of the given centre and radius flown at speed (counter-clockwise).
Trajectory circle(const Eigen::Vector3d& centre, double radius_m, double speed_mps);
// Straight line from start at constant velocity.
Trajectory straight(const Eigen::Vector3d& start, const Eigen::Vector3d& velocity);

struct StreamConfig {
  double scan_period_s = 0.01;
  int background_points = 2400;          // per scan, on a ground plane and far walls
  double uav_size_m = 0.4;               // diameter of the UAV's disc of points
  double points_at_4m = 40.0;            // N_4, points on the UAV per scan at 4 m
  double noise_m = 0.02;                 // isotropic point noise (1 sigma)
  std::vector<Eigen::Vector3d> clutter;  // centres of static clutter blobs
  double clutter_radius_m = 0.15;
  int clutter_points = 20;                        // per blob per scan
  std::vector<std::pair<double, double>> hidden;  // [from, to) seconds with no UAV points
  double invalid_fraction = 0.0;  // share of background replaced by NaN or (0,0,0) points
  // Slotted: every scan holds exactly `slots` points in time order, one per firing slot of
  // period / slots (the Horizon: 2,400 per 10 ms, 4.167 us apart), unused slots as (0,0,0), so
  // that packets encoded from it carry the points' true times.
  bool slotted = false;
  int slots = 2400;
  std::uint64_t seed = 1;
  core::TimeNs t0_ns = 1'000'000'000;  // sensor time of the stream's t = 0
};

// The tracker configured for a stream of this fixture: its N_4, and no body-centre correction (the
// fixture's UAV is a symmetric disc about the truth, not the near side a LiDAR sees).
core::DualTrackerConfig tracker_config_for(const StreamConfig& stream,
                                           core::DualTrackerConfig base = {});

class SyntheticStream {
 public:
  SyntheticStream(StreamConfig config, Trajectory trajectory);

  // Generates the next scan; the span stays valid until the next call.
  std::span<const core::Point> next_scan();
  core::TimeNs scan_time_ns() const { return scan_t_ns_; }  // time of the last generated scan
  double scan_time_s() const { return seconds(scan_t_ns_); }
  Eigen::Vector3d truth_at(double t_s) const { return trajectory_(t_s); }
  double seconds(core::TimeNs t) const { return core::to_seconds(t - c_.t0_ns); }
  int uav_points_in_last_scan() const { return uav_points_; }
  const StreamConfig& config() const { return c_; }

 private:
  bool hidden(double t_s) const;

  StreamConfig c_;
  Trajectory trajectory_;
  std::mt19937_64 rng_;
  std::vector<core::Point> points_;
  std::vector<int> slot_order_;
  std::int64_t index_ = 0;
  core::TimeNs scan_t_ns_ = 0;
  int uav_points_ = 0;
};

}  // namespace uavtrack::synthetic
