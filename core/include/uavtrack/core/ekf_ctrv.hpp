#pragma once
// Constant turn rate and velocity (CTRV) in the plane, constant vertical velocity, for the EKF.
// State: x y z v yaw yaw_rate vz (v is the planar speed, yaw the planar heading).

#include <Eigen/Core>

#include "uavtrack/core/motion_noise.hpp"

namespace uavtrack::core {

struct EkfCtrv {
  static constexpr int kDim = 7;
  static constexpr const char* kName = "ekf";
  enum Index { kX = 0, kY, kZ, kV, kYaw, kYawRate, kVz };
  using Vec = Eigen::Matrix<double, kDim, 1>;
  using Mat = Eigen::Matrix<double, kDim, kDim>;
  using VelJac = Eigen::Matrix<double, 3, kDim>;

  // f(x, dt): exact motion on a circle (a straight line when yaw_rate is 0).
  static Vec propagate(const Vec& x, double dt);
  // df/dx evaluated at the prior state x.
  static Mat jacobian(const Vec& x, double dt);
  static Mat process_noise(const Vec& x, double dt, const ProcessNoise& q);
  static void predict(Vec& x, Mat& P, double dt, const ProcessNoise& q);

  static Eigen::Vector3d position(const Vec& x) { return x.head<3>(); }
  static Eigen::Vector3d velocity(const Vec& x);
  static VelJac velocity_jacobian(const Vec& x);

  static Vec difference(const Vec& a, const Vec& b);  // yaw difference wrapped to (-pi, pi]
  static void normalize(Vec& x);

  static Vec from_kinematics(const Eigen::Vector3d& p, const Eigen::Vector3d& v);
};

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace uavtrack::core
