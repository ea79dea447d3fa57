#include "uavtrack/core/ekf_ctrv.hpp"

#include <cmath>
#include <numbers>

#include "turn_terms.hpp"

namespace uavtrack::core {

double wrap_angle(double a) {
  if (!std::isfinite(a)) return a;
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

using detail::turn_terms;
using detail::TurnTerms;

EkfCtrv::Vec EkfCtrv::propagate(const Vec& x, double dt) {
  const double v = x[kV], yaw = x[kYaw], w = x[kYawRate];
  const TurnTerms k = turn_terms(w * dt);
  const double c = std::cos(yaw), s = std::sin(yaw);
  Vec out = x;
  // x += v/w (sin(yaw + w dt) - sin yaw), y += v/w (cos yaw - cos(yaw + w dt)), as v dt (...)
  out[kX] += v * dt * (c * k.s1 - s * k.c1);
  out[kY] += v * dt * (s * k.s1 + c * k.c1);
  out[kZ] += x[kVz] * dt;
  out[kYaw] = wrap_angle(yaw + w * dt);
  return out;
}

EkfCtrv::Mat EkfCtrv::jacobian(const Vec& x, double dt) {
  const double v = x[kV], yaw = x[kYaw], w = x[kYawRate];
  const TurnTerms k = turn_terms(w * dt);
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double dx = v * dt * (c * k.s1 - s * k.c1);
  const double dy = v * dt * (s * k.s1 + c * k.c1);
  Mat F = Mat::Identity();
  F(kX, kV) = dt * (c * k.s1 - s * k.c1);
  F(kY, kV) = dt * (s * k.s1 + c * k.c1);
  F(kX, kYaw) = -dy;  // the yaw term the original implementation left out
  F(kY, kYaw) = dx;
  F(kX, kYawRate) = v * dt * dt * (c * k.ds1 - s * k.dc1);
  F(kY, kYawRate) = v * dt * dt * (s * k.ds1 + c * k.dc1);
  F(kZ, kVz) = dt;
  F(kYaw, kYawRate) = dt;
  return F;
}

EkfCtrv::Mat EkfCtrv::process_noise(const Vec& x, double dt, const ProcessNoise& q) {
  Mat Q = Mat::Zero();
  const double c = std::cos(x[kYaw]), s = std::sin(x[kYaw]);
  // Along-track acceleration: (along-track position, speed) block, mapped onto x and y.
  const AxisNoise a = white_acceleration_noise(q.accel, dt);
  Q(kX, kX) = a.pp * c * c;
  Q(kY, kY) = a.pp * s * s;
  Q(kX, kY) = Q(kY, kX) = a.pp * c * s;
  Q(kX, kV) = Q(kV, kX) = a.pv * c;
  Q(kY, kV) = Q(kV, kY) = a.pv * s;
  Q(kV, kV) = a.vv;
  const AxisNoise r = white_acceleration_noise(q.yaw_accel, dt);
  Q(kYaw, kYaw) = r.pp;
  Q(kYaw, kYawRate) = Q(kYawRate, kYaw) = r.pv;
  Q(kYawRate, kYawRate) = r.vv;
  const AxisNoise z = white_acceleration_noise(q.vertical_accel, dt);
  Q(kZ, kZ) = z.pp;
  Q(kZ, kVz) = Q(kVz, kZ) = z.pv;
  Q(kVz, kVz) = z.vv;
  return Q;
}

void EkfCtrv::predict(Vec& x, Mat& P, double dt, const ProcessNoise& q) {
  const Mat F = jacobian(x, dt);  // at the prior state
  const Mat Q = process_noise(x, dt, q);
  x = propagate(x, dt);  // the predicted state is written back
  P = F * P * F.transpose() + Q;
}

Eigen::Vector3d EkfCtrv::velocity(const Vec& x) {
  return {x[kV] * std::cos(x[kYaw]), x[kV] * std::sin(x[kYaw]), x[kVz]};
}

EkfCtrv::VelJac EkfCtrv::velocity_jacobian(const Vec& x) {
  const double c = std::cos(x[kYaw]), s = std::sin(x[kYaw]);
  VelJac J = VelJac::Zero();
  J(0, kV) = c;
  J(1, kV) = s;
  J(0, kYaw) = -x[kV] * s;
  J(1, kYaw) = x[kV] * c;
  J(2, kVz) = 1.0;
  return J;
}

EkfCtrv::Vec EkfCtrv::difference(const Vec& a, const Vec& b) {
  Vec d = a - b;
  d[kYaw] = wrap_angle(d[kYaw]);
  return d;
}

void EkfCtrv::normalize(Vec& x) { x[kYaw] = wrap_angle(x[kYaw]); }

EkfCtrv::Vec EkfCtrv::from_kinematics(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  Vec x;
  const double speed = std::hypot(v.x(), v.y());
  x << p, speed, speed > 0.0 ? std::atan2(v.y(), v.x()) : 0.0, 0.0, v.z();
  return x;
}

}  // namespace uavtrack::core
