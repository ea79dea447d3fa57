#pragma once
// Constant-velocity model for the linear Kalman filter. State: x y z vx vy vz.

#include <Eigen/Core>

#include "uavtrack/core/motion_noise.hpp"

namespace uavtrack::core {

struct KfCv {
  static constexpr int kDim = 6;
  static constexpr const char* kName = "kf";
  using Vec = Eigen::Matrix<double, kDim, 1>;
  using Mat = Eigen::Matrix<double, kDim, kDim>;
  using VelJac = Eigen::Matrix<double, 3, kDim>;

  static Mat transition(double dt);
  static Mat process_noise(double dt, const ProcessNoise& q);
  // x <- F x, P <- F P F^T + Q
  static void predict(Vec& x, Mat& P, double dt, const ProcessNoise& q);

  static Eigen::Vector3d position(const Vec& x) { return x.head<3>(); }
  static Eigen::Vector3d velocity(const Vec& x) { return x.tail<3>(); }
  static VelJac velocity_jacobian(const Vec& x);

  static Vec difference(const Vec& a, const Vec& b) { return a - b; }
  static void normalize(Vec&) {}

  static Vec from_kinematics(const Eigen::Vector3d& p, const Eigen::Vector3d& v);
};

}  // namespace uavtrack::core
