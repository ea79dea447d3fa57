#include "uavtrack/core/kf_cv.hpp"

namespace uavtrack::core {

KfCv::Mat KfCv::transition(double dt) {
  Mat F = Mat::Identity();
  F.topRightCorner<3, 3>() = dt * Eigen::Matrix3d::Identity();
  return F;
}

KfCv::Mat KfCv::process_noise(double dt, const ProcessNoise& q) {
  Mat Q = Mat::Zero();
  const double density[3] = {q.accel, q.accel, q.vertical_accel};
  for (int i = 0; i < 3; ++i) {
    const AxisNoise n = white_acceleration_noise(density[i], dt);
    Q(i, i) = n.pp;
    Q(i, i + 3) = Q(i + 3, i) = n.pv;
    Q(i + 3, i + 3) = n.vv;
  }
  return Q;
}

void KfCv::predict(Vec& x, Mat& P, double dt, const ProcessNoise& q) {
  const Mat F = transition(dt);
  x = F * x;
  P = F * P * F.transpose() + process_noise(dt, q);
}

KfCv::VelJac KfCv::velocity_jacobian(const Vec&) {
  VelJac J = VelJac::Zero();
  J.rightCols<3>() = Eigen::Matrix3d::Identity();
  return J;
}

KfCv::Vec KfCv::from_kinematics(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  Vec x;
  x << p, v;
  return x;
}

}  // namespace uavtrack::core
