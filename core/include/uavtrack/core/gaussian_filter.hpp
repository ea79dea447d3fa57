#pragma once
// A Gaussian filter over a motion model (KfCv or EkfCtrv) with a lag-aware position measurement.
//
// The weighted mean of points gathered over a window observes where the target was tau seconds
// before the scan time, so the measurement function is h(x) = p - tau v(x): exact for constant
// velocity, and zero lag bias for dense windows. With tau = 0 it is the paper's plain position.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "uavtrack/core/motion_noise.hpp"
#include "uavtrack/core/weighting.hpp"

namespace uavtrack::core {

struct UpdateOutcome {
  bool accepted = false;
  double nis = 0.0;  // normalised innovation squared (squared Mahalanobis distance)
};

template <typename Model>
struct Gaussian {
  typename Model::Vec x = Model::Vec::Zero();
  typename Model::Mat P = Model::Mat::Identity();
};

template <typename Model>
Eigen::Vector3d measure(const typename Model::Vec& x, double tau_s) {
  return Model::position(x) - tau_s * Model::velocity(x);
}

template <typename Model>
Eigen::Matrix<double, 3, Model::kDim> measure_jacobian(const typename Model::Vec& x, double tau_s) {
  Eigen::Matrix<double, 3, Model::kDim> H = -tau_s * Model::velocity_jacobian(x);
  H.template leftCols<3>() += Eigen::Matrix3d::Identity();
  return H;
}

template <typename Model>
void predict(Gaussian<Model>& g, double dt, const ProcessNoise& q) {
  Model::predict(g.x, g.P, dt, q);
}

// Gated update in Joseph form: P = (I - K H) P (I - K H)^T + K R K^T.
template <typename Model>
UpdateOutcome update(Gaussian<Model>& g, const Measurement& m, double gate) {
  using Mat = typename Model::Mat;
  const Eigen::Matrix<double, 3, Model::kDim> H = measure_jacobian<Model>(g.x, m.tau_s);
  const Eigen::Vector3d y = m.z - measure<Model>(g.x, m.tau_s);
  const Eigen::Matrix3d S = H * g.P * H.transpose() + m.R;
  const Eigen::LLT<Eigen::Matrix3d> llt(S);
  if (llt.info() != Eigen::Success || !y.allFinite()) return {false, 0.0};
  const double nis = y.dot(llt.solve(y));
  if (!(nis <= gate)) return {false, nis};
  const Eigen::Matrix<double, Model::kDim, 3> K = llt.solve(H * g.P).transpose();
  g.x += K * y;
  Model::normalize(g.x);
  const Mat I_KH = Mat::Identity() - K * H;
  g.P = I_KH * g.P * I_KH.transpose() + K * m.R * K.transpose();
  g.P = (0.5 * (g.P + g.P.transpose())).eval();  // eval: P is both source and target
  return {true, nis};
}

// Position and velocity with their joint 6x6 covariance, whatever the model's state.
struct Kinematics {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
};

template <typename Model>
Kinematics kinematics(const Gaussian<Model>& g) {
  Eigen::Matrix<double, 6, Model::kDim> J = Eigen::Matrix<double, 6, Model::kDim>::Zero();
  J.template topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity();
  J.template bottomRows<3>() = Model::velocity_jacobian(g.x);
  return {Model::position(g.x), Model::velocity(g.x), J * g.P * J.transpose()};
}

}  // namespace uavtrack::core
