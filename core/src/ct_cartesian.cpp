#include "uavtrack/core/ct_cartesian.hpp"

#include <cmath>

#include "turn_terms.hpp"

namespace uavtrack::core {

using detail::turn_terms;
using detail::TurnTerms;

CtCartesian::Vec CtCartesian::propagate(const Vec& x, double dt) {
  const double vx = x[kVx], vy = x[kVy], w = x[kW];
  const TurnTerms k = turn_terms(w * dt);
  const double c = std::cos(w * dt), s = std::sin(w * dt);
  Vec out = x;
  // x += sin(w dt)/w vx - (1 - cos(w dt))/w vy, y += (1 - cos(w dt))/w vx + sin(w dt)/w vy
  out[kX] += dt * (k.s1 * vx - k.c1 * vy);
  out[kY] += dt * (k.c1 * vx + k.s1 * vy);
  out[kZ] += dt * x[kVz];
  out[kVx] = c * vx - s * vy;
  out[kVy] = s * vx + c * vy;
  return out;
}

CtCartesian::Mat CtCartesian::jacobian(const Vec& x, double dt) {
  const double vx = x[kVx], vy = x[kVy], w = x[kW];
  const TurnTerms k = turn_terms(w * dt);
  const double c = std::cos(w * dt), s = std::sin(w * dt);
  Mat F = Mat::Identity();
  F(kX, kVx) = dt * k.s1;
  F(kX, kVy) = -dt * k.c1;
  F(kY, kVx) = dt * k.c1;
  F(kY, kVy) = dt * k.s1;
  F(kX, kW) = dt * dt * (k.ds1 * vx - k.dc1 * vy);
  F(kY, kW) = dt * dt * (k.dc1 * vx + k.ds1 * vy);
  F(kVx, kVx) = c;
  F(kVx, kVy) = -s;
  F(kVy, kVx) = s;
  F(kVy, kVy) = c;
  F(kVx, kW) = -dt * (s * vx + c * vy);
  F(kVy, kW) = dt * (c * vx - s * vy);
  F(kZ, kVz) = dt;
  return F;
}

namespace {
void add_axis(CtCartesian::Mat& Q, int p, int v, double density, double dt) {
  const AxisNoise n = white_acceleration_noise(density, dt);
  Q(p, p) += n.pp;
  Q(p, v) += n.pv;
  Q(v, p) += n.pv;
  Q(v, v) += n.vv;
}
}  // namespace

CtCartesian::Mat CtCartesian::process_noise(double dt, const ProcessNoise& q) {
  Mat Q = Mat::Zero();
  add_axis(Q, kX, kVx, q.accel, dt);
  add_axis(Q, kY, kVy, q.accel, dt);
  add_axis(Q, kZ, kVz, q.vertical_accel, dt);
  Q(kW, kW) = q.yaw_accel * dt;
  return Q;
}

void CtCartesian::predict(Vec& x, Mat& P, double dt, const ProcessNoise& q) {
  const Mat F = jacobian(x, dt);  // at the prior state
  x = propagate(x, dt);
  P = F * P * F.transpose() + process_noise(dt, q);
}

void CtCartesian::predict_mode(ImmMode mode, Vec& x, Mat& P, double dt, const ProcessNoise& q,
                               double manoeuvre_accel, double straight_turn_sigma) {
  if (mode == ImmMode::turning) {
    predict(x, P, dt, q);
    return;
  }
  // A line: the turn rate plays no part and is set to zero.
  Mat F = Mat::Identity();
  F(kX, kVx) = F(kY, kVy) = F(kZ, kVz) = dt;
  F(kW, kW) = 0.0;
  ProcessNoise line = q;
  line.yaw_accel = 0.0;
  if (mode == ImmMode::manoeuvring) line.accel = line.vertical_accel = manoeuvre_accel;
  x = F * x;
  P = F * P * F.transpose() + process_noise(dt, line);
  P(kW, kW) = straight_turn_sigma * straight_turn_sigma;
}

CtCartesian::VelJac CtCartesian::velocity_jacobian(const Vec&) {
  VelJac J = VelJac::Zero();
  J.block<3, 3>(0, kVx) = Eigen::Matrix3d::Identity();
  return J;
}

CtCartesian::Vec CtCartesian::from_kinematics(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  Vec x;
  x << p, v, 0.0;
  return x;
}

}  // namespace uavtrack::core
