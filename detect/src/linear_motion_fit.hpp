#pragma once
// Least squares of position against time, p(t) = p_mean + v (t - t_mean): a cluster's or a sparse
// track's motion over the times of its points.

#include <Eigen/Core>
#include <cstddef>

namespace uavtrack::detect {

struct LinearMotionFit {
  Eigen::Vector3d p_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // zero when all times are equal
  double t_mean = 0.0;
  double time_variance = 0.0;  // of the samples' times, s^2
  Eigen::Vector3d at(double t) const { return p_mean + v * (t - t_mean); }
};

// sample(k) for k in [0, n) gives the k-th point's position and writes its time to t; n > 0.
template <typename Sample>
LinearMotionFit fit_linear_motion(std::size_t n, Sample sample) {
  LinearMotionFit f;
  double t = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    f.p_mean += sample(k, t);
    f.t_mean += t;
  }
  const auto count = static_cast<double>(n);
  f.p_mean /= count;
  f.t_mean /= count;
  double stt = 0.0;
  Eigen::Vector3d spt = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d p = sample(k, t);
    const double dt = t - f.t_mean;
    stt += dt * dt;
    spt += dt * (p - f.p_mean);
  }
  if (stt > 0.0) f.v = spt / stt;
  f.time_variance = stt / count;
  return f;
}

}  // namespace uavtrack::detect
