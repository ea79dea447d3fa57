#include <catch2/catch.hpp>

#include "uavtrack/core/kf_cv.hpp"

using namespace uavtrack::core;

namespace {
double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
}  // namespace

TEST_CASE("KfCv transition for dt = 0.1") {
  const KfCv::Mat F = KfCv::transition(0.1);
  KfCv::Mat expected = KfCv::Mat::Identity();
  for (int i = 0; i < 3; ++i) expected(i, i + 3) = 0.1;  // position += dt * velocity
  CHECK(max_abs(F - expected) == 0.0);
  CHECK(max_abs(KfCv::transition(0.0) - KfCv::Mat::Identity()) == 0.0);
}

TEST_CASE("KfCv process noise per axis is q times (dt^3/3, dt^2/2, dt)") {
  ProcessNoise q;
  q.accel = 2.0;
  q.vertical_accel = 3.0;
  q.yaw_accel = 99.0;  // not used by the CV model
  const KfCv::Mat Q = KfCv::process_noise(0.1, q);
  KfCv::Mat expected = KfCv::Mat::Zero();
  for (int i = 0; i < 2; ++i) {
    expected(i, i) = 2.0 * 0.001 / 3.0;                        // 6.6667e-4
    expected(i, i + 3) = expected(i + 3, i) = 2.0 * 0.01 / 2;  // 0.01
    expected(i + 3, i + 3) = 2.0 * 0.1;                        // 0.2
  }
  expected(2, 2) = 3.0 * 0.001 / 3.0;                  // 0.001
  expected(2, 5) = expected(5, 2) = 3.0 * 0.01 / 2.0;  // 0.015
  expected(5, 5) = 3.0 * 0.1;                          // 0.3
  CHECK(max_abs(Q - expected) < 1e-15);
  CHECK(Q(0, 0) == Approx(6.666666666666667e-4));
  CHECK(Q(5, 5) == Approx(0.3));
  CHECK(Q(0, 1) == 0.0);  // axes independent
  CHECK(Q(0, 4) == 0.0);
  CHECK(max_abs(KfCv::process_noise(0.0, q)) == 0.0);
  // The white_acceleration_noise helper itself: q = 4, dt = 0.5 -> 4/24, 0.5, 2.
  const AxisNoise n = white_acceleration_noise(4.0, 0.5);
  CHECK(n.pp == Approx(4.0 * 0.125 / 3.0));
  CHECK(n.pv == Approx(0.5));
  CHECK(n.vv == Approx(2.0));
}

TEST_CASE("KfCv predict of a known state and covariance") {
  KfCv::Vec x;
  x << 1, 2, 3, 4, 5, 6;
  KfCv::Mat P = KfCv::Mat::Identity();
  ProcessNoise q;
  q.accel = 2.0;
  q.vertical_accel = 3.0;
  KfCv::predict(x, P, 0.5, q);
  // x + 0.5 v: (1 + 2, 2 + 2.5, 3 + 3)
  KfCv::Vec expected_x;
  expected_x << 3, 4.5, 6, 4, 5, 6;
  CHECK(max_abs(x - expected_x) < 1e-15);
  // Per axis F P F^T = [[1 + dt^2, dt], [dt, 1]] = [[1.25, 0.5], [0.5, 1]], plus
  // Q(q=2) = [[2*0.125/3, 2*0.25/2], [., 2*0.5]] = [[0.083333, 0.25], [., 1]]
  // Q(q=3) = [[0.125, 0.375], [., 1.5]]
  CHECK(P(0, 0) == Approx(1.25 + 1.0 / 12.0));  // 1.333333
  CHECK(P(0, 3) == Approx(0.75));
  CHECK(P(3, 0) == Approx(0.75));
  CHECK(P(3, 3) == Approx(2.0));
  CHECK(P(1, 1) == Approx(1.25 + 1.0 / 12.0));
  CHECK(P(2, 2) == Approx(1.375));
  CHECK(P(2, 5) == Approx(0.875));
  CHECK(P(5, 5) == Approx(2.5));
  CHECK(P(0, 1) == 0.0);
  CHECK(P(0, 5) == 0.0);
  CHECK(max_abs(P - P.transpose()) == 0.0);
}

TEST_CASE("KfCv accessors and velocity_jacobian") {
  const KfCv::Vec x = KfCv::from_kinematics({1.0, -2.0, 3.0}, {0.5, 0.25, -1.0});
  CHECK(KfCv::position(x) == Eigen::Vector3d(1.0, -2.0, 3.0));
  CHECK(KfCv::velocity(x) == Eigen::Vector3d(0.5, 0.25, -1.0));
  const KfCv::VelJac J = KfCv::velocity_jacobian(x);
  KfCv::VelJac expected = KfCv::VelJac::Zero();
  expected.rightCols<3>() = Eigen::Matrix3d::Identity();  // d velocity / d (vx, vy, vz)
  CHECK(max_abs(J - expected) == 0.0);
  // Linear model: J x is the velocity.
  CHECK(max_abs(J * x - KfCv::velocity(x)) == 0.0);
  KfCv::Vec y = x;
  KfCv::normalize(y);
  CHECK(y == x);
  CHECK(KfCv::difference(x, y) == KfCv::Vec::Zero());
}
