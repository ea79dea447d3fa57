#pragma once
// Position error of an estimated trajectory against ground truth, and the rule that calls a track
// diverged or incomplete ('N/A' in the tables).

#include <Eigen/Core>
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

struct TrackError {
  double rmse_m = 0.0;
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
