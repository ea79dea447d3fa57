#pragma once
// Constant turn rate and velocity with the velocity in Cartesian form: state x y z vx vy vz w (w
// the turn rate about the vertical). The same motion as EkfCtrv (a circle at constant speed in the
// plane, constant vertical velocity), but the planar velocity is (vx, vy) rather than speed and
// heading, so nothing is singular at rest: a stop, a hover and a reversal need no heading. The
// position measurement is linear in this state, the motion is not (in w): an EKF.
//
// Modes of the IMM (imm.hpp) over this state: straight (constant velocity, the turn rate held at
// zero), turning (the turn rate a random walk), manoeuvring (constant velocity with a larger
// white acceleration: stops, reversals, dashes).

#include <Eigen/Core>

#include "uavtrack/core/motion_noise.hpp"

namespace uavtrack::core {

enum class ImmMode { straight = 0, turning = 1, manoeuvring = 2 };
inline constexpr int kImmModes = 3;

struct CtCartesian {
  static constexpr int kDim = 7;
  static constexpr const char* kName = "imm";
  enum Index { kX = 0, kY, kZ, kVx, kVy, kVz, kW };
  using Vec = Eigen::Matrix<double, kDim, 1>;
  using Mat = Eigen::Matrix<double, kDim, kDim>;
  using VelJac = Eigen::Matrix<double, 3, kDim>;

  // f(x, dt) of the turning mode: exact motion on a circle (a line when w is 0).
  static Vec propagate(const Vec& x, double dt);
  // df/dx at the prior state x.
  static Mat jacobian(const Vec& x, double dt);
  // White acceleration of density q.accel in x and y, q.vertical_accel in z, and a random walk of
  // the turn rate of density q.yaw_accel.
  static Mat process_noise(double dt, const ProcessNoise& q);
  // The turning mode (also the prediction of a fused estimate).
  static void predict(Vec& x, Mat& P, double dt, const ProcessNoise& q);
  // One mode: straight and manoeuvring move in a line and set the turn rate to zero (with
  // variance straight_turn_sigma^2); manoeuvring uses manoeuvre_accel for q.accel and
  // q.vertical_accel.
  static void predict_mode(ImmMode mode, Vec& x, Mat& P, double dt, const ProcessNoise& q,
                           double manoeuvre_accel, double straight_turn_sigma);

  static Eigen::Vector3d position(const Vec& x) { return x.head<3>(); }
  static Eigen::Vector3d velocity(const Vec& x) { return x.segment<3>(kVx); }
  static VelJac velocity_jacobian(const Vec& x);

  static Vec difference(const Vec& a, const Vec& b) { return a - b; }
  static void normalize(Vec&) {}

  static Vec from_kinematics(const Eigen::Vector3d& p, const Eigen::Vector3d& v);
};

}  // namespace uavtrack::core
