#pragma once
// Position error of an estimated trajectory against ground truth, and the rule that calls a track
// diverged or incomplete ('N/A' in the tables).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>

#include "uavtrack/core/point.hpp"

namespace uavtrack::core {

struct TimedPosition {
  TimeNs t_ns = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

// Truth (sorted by time) linearly interpolated at t; nothing outside its span.
std::optional<Eigen::Vector3d> interpolate(std::span<const TimedPosition> truth, TimeNs t);

struct ErrorRule {
  double divergence_m = 1.0;      // any error above this: diverged
  double min_completeness = 0.9;  // states for less than this share of the truth's span: incomplete
  double state_period_s = 0.01;   // one state expected per scan
};
std::string describe(const ErrorRule& r);

// The error split along the sensor's line of sight to the truth (the sensor at the origin):
// radial (positive: beyond the UAV), horizontal-tangential (positive: to the left of the line of
// sight, seen from above) and vertical (the third axis, positive upwards). A LiDAR sees the near
// side of the UAV, so a bias shows as a negative mean radial error.
struct ErrorComponents {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // radial, tangential, vertical, m
  Eigen::Vector3d rms = Eigen::Vector3d::Zero();
};

// The line-of-sight axes at a truth position p: rows radial, tangential, vertical (orthonormal).
Eigen::Matrix3d line_of_sight_axes(const Eigen::Vector3d& p);

struct TrackError {
  double rmse_m = 0.0;
  ErrorComponents components;
  double max_error_m = 0.0;
  double completeness = 0.0;  // states matched / states expected over the truth's span, at most 1
  std::size_t matched = 0;    // estimates inside the truth's span
  bool diverged = false;
  bool incomplete = false;
  bool not_available() const { return diverged || incomplete; }
};

TrackError evaluate(std::span<const TimedPosition> estimate, std::span<const TimedPosition> truth,
                    const ErrorRule& rule = {});

}  // namespace uavtrack::core
