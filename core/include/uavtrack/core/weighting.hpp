#pragma once
// Time-decay weighting of the gathered points and the weighted-mean position measurement.

#include <Eigen/Core>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/core/point.hpp"

namespace uavtrack::core {

enum class Decay { none, linear, exponential };

struct WeightingConfig {
  Decay decay = Decay::exponential;
  double gamma_per_s = 10.0;  // exponential decay rate (paper Eq. 1)
};
ConfigErrors validate(const WeightingConfig& c, const std::string& prefix = "weighting");

// Weight of a point of age age_s = t_scan - t_point (s). horizon_s is the span of the window the
// point comes from; linear decay falls from 1 at age 0 to 0 at the horizon.
double decay_weight(const WeightingConfig& c, double age_s, double horizon_s);

// w = exp(-gamma (t_scan - t_point))  (paper Eq. 1)
double exponential_weight(double gamma_per_s, double age_s);

// Accumulates weighted points relative to a reference point (numerically safe far from origin).
class WeightedMean {
 public:
  explicit WeightedMean(const Eigen::Vector3d& reference = Eigen::Vector3d::Zero())
      : ref_(reference) {}

  void add(const Point& p, double weight, double age_s);

  int count() const { return count_; }
  double weight_sum() const { return sum_w_; }
  // Kish's effective sample size, (sum w)^2 / sum w^2.
  double effective_count() const { return sum_w2_ > 0.0 ? sum_w_ * sum_w_ / sum_w2_ : 0.0; }
  Eigen::Vector3d mean() const;
  Eigen::Matrix3d covariance() const;  // weighted spread of the points about the mean
  double mean_age_s() const { return sum_w_ > 0.0 ? sum_w_age_ / sum_w_ : 0.0; }

 private:
  Eigen::Vector3d ref_;
  Eigen::Vector3d sum_wp_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_wpp_ = Eigen::Matrix3d::Zero();
  double sum_w_ = 0.0;
  double sum_w2_ = 0.0;
  double sum_w_age_ = 0.0;
  int count_ = 0;
};

enum class NoiseModel {
  fixed,   // R = sigma^2 I, as in the paper
  spread,  // R = C / effective count + floor^2 I, C the point spread shrunk towards point_sigma
};

struct MeasurementNoiseConfig {
  NoiseModel model = NoiseModel::spread;
  double fixed_sigma_m = 0.05;
  double floor_sigma_m = 0.01;
  // Expected spread of one point about the UAV's centre (a 0.4 m body: 0.4 / sqrt(12)); it keeps a
  // measurement of one or two points from claiming the precision of a large cluster.
  double point_sigma_m = 0.12;
  double prior_points = 3.0;  // weight of point_sigma against the observed spread
};
ConfigErrors validate(const MeasurementNoiseConfig& c, const std::string& prefix = "noise");

// A position measurement: the weighted mean of the points, observed tau_s before the scan time.
struct Measurement {
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double tau_s = 0.0;  // weighted mean age of the points
  int points = 0;
};

Measurement make_measurement(const WeightedMean& mean, const MeasurementNoiseConfig& c);

}  // namespace uavtrack::core
