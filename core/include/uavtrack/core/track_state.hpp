#pragma once
// What the tracker reports after each scan.

#include <Eigen/Core>
#include <cstdint>

#include "uavtrack/core/point.hpp"

namespace uavtrack::core {

enum class TrackStatus : std::uint8_t {
  waiting,   // no track started
  tracking,  // at least one estimator had a measurement this scan
  coasting,  // no measurement this scan; predicting
  lost,      // no measurement for longer than the configured time; waiting for a new start
};
const char* to_string(TrackStatus s);

// Why a track ended (status lost).
enum class EndReason : std::uint8_t { none, no_points, background, diverged };
const char* to_string(EndReason r);

struct EstimatorReport {
  bool active = false;     // this estimator runs in the configured tracker
  bool measured = false;   // it had a measurement this scan that passed the gate
  int window_scans = 0;    // window length used for this scan
  int points = 0;          // points gathered (uav_mode: inside the UAV-sized group)
  double nis = 0.0;        // normalised innovation squared of its measurement
  bool gated_out = false;  // it had a measurement, but the gate refused it
};

struct TrackState {
  TimeNs t_ns = 0;
  std::uint64_t scan_index = 0;  // scans accepted since construction
  TrackStatus status = TrackStatus::waiting;
  EndReason end_reason = EndReason::none;  // set on the scan the track is lost
  bool scan_rejected = false;  // the scan was older than the previous one; nothing else changed
  bool has_estimate = false;   // position, velocity and covariance are valid
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();  // pos, vel
  double speed_mps = 0.0;
  bool has_heading = false;  // the model estimates heading and turn rate (EKF)
  double heading_rad = 0.0;
  double turn_rate_radps = 0.0;
  double omega = 0.5;  // fusion weight of AST (ICI); 0.5 for the averages
  EstimatorReport ast;
  EstimatorReport adt;
};

}  // namespace uavtrack::core
