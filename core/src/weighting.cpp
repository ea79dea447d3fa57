#include "uavtrack/core/weighting.hpp"

#include <algorithm>
#include <cmath>

namespace uavtrack::core {

ConfigErrors validate(const WeightingConfig& c, const std::string& prefix) {
  ConfigErrors e;
  check_range(e, prefix + ".gamma_per_s", c.gamma_per_s, 0.0, 1000.0);
  return e;
}

double exponential_weight(double gamma_per_s, double age_s) {
  return std::exp(-gamma_per_s * age_s);  // Eq. 1
}

double decay_weight(const WeightingConfig& c, double age_s, double horizon_s) {
  age_s = std::max(0.0, age_s);
  switch (c.decay) {
    case Decay::none:
      return 1.0;
    case Decay::linear:
      return horizon_s > 0.0 ? std::max(0.0, 1.0 - age_s / horizon_s) : 1.0;
    case Decay::exponential:
      return exponential_weight(c.gamma_per_s, age_s);
  }
  return 1.0;
}

void WeightedMean::add(const Point& p, double weight, double age_s) {
  if (!(weight > 0.0)) return;
  const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - ref_;
  sum_wp_ += weight * d;
  sum_wpp_ += weight * d * d.transpose();
  sum_w_ += weight;
  sum_w2_ += weight * weight;
  sum_w_age_ += weight * age_s;
  ++count_;
}

Eigen::Vector3d WeightedMean::mean() const {
  return sum_w_ > 0.0 ? Eigen::Vector3d(ref_ + sum_wp_ / sum_w_) : ref_;
}

Eigen::Matrix3d WeightedMean::covariance() const {
  if (!(sum_w_ > 0.0)) return Eigen::Matrix3d::Zero();
  const Eigen::Vector3d m = sum_wp_ / sum_w_;
  return sum_wpp_ / sum_w_ - m * m.transpose();
}

ConfigErrors validate(const MeasurementNoiseConfig& c, const std::string& prefix) {
  ConfigErrors e;
  check_range(e, prefix + ".fixed_sigma_m", c.fixed_sigma_m, 1e-4, 10.0);
  check_range(e, prefix + ".floor_sigma_m", c.floor_sigma_m, 1e-4, 10.0);
  check_range(e, prefix + ".point_sigma_m", c.point_sigma_m, 1e-4, 10.0);
  check_range(e, prefix + ".prior_points", c.prior_points, 0.0, 1e4);
  return e;
}

Measurement make_measurement(const WeightedMean& mean, const MeasurementNoiseConfig& c) {
  Measurement m;
  m.z = mean.mean();
  m.tau_s = mean.mean_age_s();
  m.points = mean.count();
  if (c.model == NoiseModel::fixed) {
    m.R = c.fixed_sigma_m * c.fixed_sigma_m * Eigen::Matrix3d::Identity();
  } else {
    const double n = std::max(1.0, mean.effective_count());
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const double s2 = c.point_sigma_m * c.point_sigma_m;
    const Eigen::Matrix3d spread =
        (n * mean.covariance() + c.prior_points * s2 * I) / (n + c.prior_points);
    m.R = spread / n + c.floor_sigma_m * c.floor_sigma_m * I;
  }
  return m;
}

}  // namespace uavtrack::core
