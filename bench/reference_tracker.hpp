#pragma once
// The original implementation's approach, as the benchmark's yardstick: each scan, concatenate the
// window into one cloud, build a KD-tree over it (nanoflann), radius-search around the prediction,
// average with decay weights, update a constant-velocity Kalman filter. Run for AST and ADT.

#include <Eigen/Core>
#include <deque>
#include <span>
#include <vector>

#include "uavtrack/core/gaussian_filter.hpp"
#include "uavtrack/core/kf_cv.hpp"
#include "uavtrack/core/scan.hpp"

namespace uavtrack::bench {

class ReferenceTracker {
 public:
  ReferenceTracker(int sparse_scans, int dense_scans, double radius_m);
  void start(const Eigen::Vector3d& p);
  // Returns the fused (averaged) position.
  Eigen::Vector3d step(const core::ScanView& scan);

 private:
  void track(core::Gaussian<core::KfCv>& filter, int scans, core::TimeNs t, double dt);

  int sparse_scans_, dense_scans_;
  double radius_m_;
  std::deque<std::vector<core::Point>> window_;
  std::vector<core::Point> cloud_;
  core::Gaussian<core::KfCv> sparse_, dense_;
  core::TimeNs last_t_ = 0;
};

}  // namespace uavtrack::bench
