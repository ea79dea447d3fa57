#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "uavtrack/core/ekf_ctrv.hpp"

using namespace uavtrack::core;
using Vec = EkfCtrv::Vec;
using Mat = EkfCtrv::Mat;

namespace {

constexpr double kPi = std::numbers::pi;

Vec state(double x, double y, double z, double v, double yaw, double w, double vz) {
  Vec s;
  s << x, y, z, v, yaw, w, vz;
  return s;
}

// Position on the circle after time t: centre (x_c, y_c) = p0 + R (-sin yaw0, cos yaw0) with
// R = v / w, and p(t) = (x_c + R cos phi, y_c + R sin phi) with phi = yaw0 + w t - pi/2.
Eigen::Vector3d circle(const Vec& s0, double t) {
  const double R = s0[EkfCtrv::kV] / s0[EkfCtrv::kYawRate];
  const double yaw0 = s0[EkfCtrv::kYaw];
  const double xc = s0[EkfCtrv::kX] - R * std::sin(yaw0);
  const double yc = s0[EkfCtrv::kY] + R * std::cos(yaw0);
  const double phi = yaw0 + s0[EkfCtrv::kYawRate] * t - kPi / 2.0;
  return {xc + R * std::cos(phi), yc + R * std::sin(phi), s0[EkfCtrv::kZ] + s0[EkfCtrv::kVz] * t};
}

// Reference displacement in a form accurate for any turn angle th = w dt: sin(th)/th and
// 2 sin^2(th/2)/th, both accurate to rounding for tiny th; the straight line at th = 0.
Eigen::Vector3d reference_position(const Vec& s0, double dt) {
  const double v = s0[EkfCtrv::kV], yaw = s0[EkfCtrv::kYaw];
  const double th = s0[EkfCtrv::kYawRate] * dt;
  double s1 = 1.0, c1 = 0.0;
  if (th != 0.0) {
    s1 = std::sin(th) / th;
    c1 = 2.0 * std::sin(th / 2.0) * std::sin(th / 2.0) / th;
  }
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {s0[EkfCtrv::kX] + v * dt * (c * s1 - s * c1),
          s0[EkfCtrv::kY] + v * dt * (s * s1 + c * c1), s0[EkfCtrv::kZ] + s0[EkfCtrv::kVz] * dt};
}

// Central differences of propagate at x, differences taken with the yaw wrapped.
Mat numeric_jacobian(const Vec& x, double dt) {
  Mat J;
  for (int j = 0; j < EkfCtrv::kDim; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    Vec xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    J.col(j) =
        EkfCtrv::difference(EkfCtrv::propagate(xp, dt), EkfCtrv::propagate(xm, dt)) / (2 * h);
  }
  return J;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("EkfCtrv propagate follows the closed-form circle") {
  for (const double w : {0.7, -1.3, 3.0}) {
    const Vec s0 = state(1.0, 2.0, 3.0, 5.0, 0.3, w, 0.2);
    INFO("yaw rate " << w);
    {  // many small steps
      Vec s = s0;
      const double dt = 0.01;
      for (int k = 1; k <= 1000; ++k) {
        s = EkfCtrv::propagate(s, dt);
        if (k % 100 == 0) {
          const Eigen::Vector3d p = circle(s0, k * dt);
          CHECK((EkfCtrv::position(s) - p).norm() < 1e-9);
          CHECK(s[EkfCtrv::kYaw] == Approx(wrap_angle(0.3 + w * k * dt)).margin(1e-9));
        }
      }
      // Speed, turn rate and climb rate are constants of the motion.
      CHECK(s[EkfCtrv::kV] == 5.0);
      CHECK(s[EkfCtrv::kYawRate] == w);
      CHECK(s[EkfCtrv::kVz] == 0.2);
    }
    {  // one long step is exact
      const Vec s = EkfCtrv::propagate(s0, 10.0);
      CHECK((EkfCtrv::position(s) - circle(s0, 10.0)).norm() < 1e-9);
      CHECK(s[EkfCtrv::kZ] == Approx(5.0));  // 3 + 0.2 * 10
      const double yaw = s[EkfCtrv::kYaw];
      CHECK(yaw > -kPi);
      CHECK(yaw <= kPi);
      CHECK(std::abs(wrap_angle(yaw - (0.3 + w * 10.0))) < 1e-9);
    }
  }
  // A hand case: a quarter circle, v = 1, w = pi/2, yaw 0 from the origin over 1 s: R = 2/pi,
  // centre (0, 2/pi), end point (2/pi, 2/pi) heading pi/2.
  const Vec q = EkfCtrv::propagate(state(0, 0, 0, 1.0, 0.0, kPi / 2.0, 0.0), 1.0);
  CHECK(q[EkfCtrv::kX] == Approx(2.0 / kPi));
  CHECK(q[EkfCtrv::kY] == Approx(2.0 / kPi));
  CHECK(q[EkfCtrv::kYaw] == Approx(kPi / 2.0));
}

TEST_CASE("EkfCtrv propagate is a straight line at zero yaw rate") {
  const Vec s0 = state(-4.0, 7.0, 1.0, 3.0, 2.5, 0.0, -0.5);
  const Vec s = EkfCtrv::propagate(s0, 2.0);
  // p + v dt (cos yaw, sin yaw): 3 * 2 * (cos 2.5, sin 2.5) = (-4.806861, 3.590832)
  CHECK(s[EkfCtrv::kX] == Approx(-4.0 + 6.0 * std::cos(2.5)));
  CHECK(s[EkfCtrv::kY] == Approx(7.0 + 6.0 * std::sin(2.5)));
  CHECK(s[EkfCtrv::kZ] == Approx(0.0));  // 1 - 0.5 * 2
  CHECK(s[EkfCtrv::kYaw] == 2.5);
  CHECK(s[EkfCtrv::kV] == 3.0);
}

TEST_CASE("EkfCtrv propagate is continuous as the yaw rate goes to zero") {
  const Vec base = state(1.0, 2.0, 3.0, 5.0, 0.4, 0.0, 0.1);
  const Eigen::Vector2d heading(std::cos(0.4), std::sin(0.4));
  const Eigen::Vector2d left(-heading.y(), heading.x());
  for (const double dt : {0.01, 0.1, 1.0}) {
    const Vec straight = EkfCtrv::propagate(base, dt);
    for (const double w : {1e-2, 1e-3, 1e-6, 1e-9, 0.0, -1e-9, -1e-6, -1e-3}) {
      Vec s0 = base;
      s0[EkfCtrv::kYawRate] = w;
      const Vec s = EkfCtrv::propagate(s0, dt);
      INFO("dt " << dt << " yaw rate " << w);
      REQUIRE(s.allFinite());
      CHECK((EkfCtrv::position(s) - reference_position(s0, dt)).norm() < 1e-13);
      // Sideways offset from the straight line: v dt (1 - cos th) / th = v dt (th/2)(1 - th^2/12)
      // to O(th^5); along track the circle falls short: v dt (sin th / th - 1) = -v dt th^2/6
      // (1 - th^2/20) to O(th^6). Both vanish smoothly with th = w dt.
      const double th = w * dt;
      const Eigen::Vector2d off = (s - straight).head<2>();
      const double side = 5.0 * dt * (th / 2.0) * (1.0 - th * th / 12.0);
      const double along = -5.0 * dt * th * th / 6.0 * (1.0 - th * th / 20.0);
      CHECK(off.dot(left) == Approx(side).epsilon(1e-9).margin(4e-15));
      CHECK(off.dot(heading) == Approx(along).epsilon(1e-9).margin(4e-15));
    }
  }
  // Across the switch to the series at |w dt| = 1e-2 the position and the Jacobian agree.
  for (const double w : {1e-2 * (1.0 - 1e-12), 1e-2 * (1.0 + 1e-12)}) {
    Vec s0 = base;
    s0[EkfCtrv::kYawRate] = w;
    CHECK((EkfCtrv::position(EkfCtrv::propagate(s0, 1.0)) - reference_position(s0, 1.0)).norm() <
          1e-14);
  }
  Vec below = base, above = base;
  below[EkfCtrv::kYawRate] = 1e-2 * (1.0 - 1e-12);
  above[EkfCtrv::kYawRate] = 1e-2 * (1.0 + 1e-12);
  CHECK(max_abs(EkfCtrv::jacobian(below, 1.0) - EkfCtrv::jacobian(above, 1.0)) < 1e-11);
}

TEST_CASE("EkfCtrv jacobian matches central differences at the prior state") {
  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> pos(-50.0, 50.0), speed(0.0, 20.0), yaw(-kPi, kPi),
      rate(-2.0, 2.0), log_rate(std::log(1e-9), std::log(1e-2)), vz(-3.0, 3.0), dt(0.005, 0.5);
  std::bernoulli_distribution negative(0.5);
  for (int i = 0; i < 200; ++i) {
    double w = rate(rng);
    if (i % 2 == 0) {  // half of the states turn slowly: |w| in 1e-9 .. 1e-2
      w = std::exp(log_rate(rng));
      if (negative(rng)) w = -w;
    }
    const Vec x = state(pos(rng), pos(rng), pos(rng), speed(rng), yaw(rng), w, vz(rng));
    const double step = dt(rng);
    const Mat F = EkfCtrv::jacobian(x, step);
    const Mat N = numeric_jacobian(x, step);
    INFO("state " << x.transpose() << " dt " << step);
    REQUIRE(F.allFinite());
    CHECK(max_abs(F - N) < 1e-6);
  }
  // A hand case: straight motion along +x, v = 2, dt = 0.5. Moving the heading by dyaw moves the
  // end point sideways by v dt dyaw = 1 dyaw, and a turn rate dw by v dt^2 / 2 dw = 0.25 dw.
  const Mat F = EkfCtrv::jacobian(state(0, 0, 0, 2.0, 0.0, 0.0, 0.0), 0.5);
  CHECK(F(EkfCtrv::kX, EkfCtrv::kV) == Approx(0.5));
  CHECK(F(EkfCtrv::kY, EkfCtrv::kYaw) == Approx(1.0));
  CHECK(F(EkfCtrv::kX, EkfCtrv::kYaw) == Approx(0.0).margin(1e-15));
  CHECK(F(EkfCtrv::kY, EkfCtrv::kYawRate) == Approx(0.25));
  CHECK(F(EkfCtrv::kYaw, EkfCtrv::kYawRate) == Approx(0.5));
  CHECK(F(EkfCtrv::kZ, EkfCtrv::kVz) == Approx(0.5));
}

TEST_CASE("EkfCtrv predict uses the Jacobian and noise at the prior state") {
  const Vec x0 = state(1.0, -1.0, 2.0, 6.0, 1.2, 0.8, 0.3);
  Mat P0 = Mat::Identity();
  P0(EkfCtrv::kV, EkfCtrv::kYaw) = P0(EkfCtrv::kYaw, EkfCtrv::kV) = 0.2;
  const ProcessNoise q;
  Vec x = x0;
  Mat P = P0;
  EkfCtrv::predict(x, P, 0.1, q);
  const Mat F = EkfCtrv::jacobian(x0, 0.1);
  CHECK(max_abs(x - EkfCtrv::propagate(x0, 0.1)) == 0.0);
  CHECK(max_abs(P - (F * P0 * F.transpose() + EkfCtrv::process_noise(x0, 0.1, q))) < 1e-14);
  // Evaluated at the predicted state instead the result would differ.
  const Mat F_post = EkfCtrv::jacobian(x, 0.1);
  CHECK(max_abs(F_post - F) > 1e-3);
}

TEST_CASE("EkfCtrv process noise maps the along-track noise onto the heading") {
  ProcessNoise q;
  q.accel = 2.0;
  q.yaw_accel = 1.0;
  q.vertical_accel = 3.0;
  const double dt = 0.1;
  // along track q = 2: pp = 2 dt^3 / 3 = 6.6667e-4, pv = 2 dt^2 / 2 = 0.01, vv = 2 dt = 0.2
  const Mat Q0 = EkfCtrv::process_noise(state(0, 0, 0, 1, 0.0, 0, 0), dt, q);
  CHECK(Q0(EkfCtrv::kX, EkfCtrv::kX) == Approx(2.0 * 0.001 / 3.0));
  CHECK(Q0(EkfCtrv::kY, EkfCtrv::kY) == Approx(0.0).margin(1e-18));
  CHECK(Q0(EkfCtrv::kX, EkfCtrv::kV) == Approx(0.01));
  CHECK(Q0(EkfCtrv::kV, EkfCtrv::kV) == Approx(0.2));
  CHECK(Q0(EkfCtrv::kYaw, EkfCtrv::kYaw) == Approx(0.001 / 3.0));
  CHECK(Q0(EkfCtrv::kYaw, EkfCtrv::kYawRate) == Approx(0.005));
  CHECK(Q0(EkfCtrv::kYawRate, EkfCtrv::kYawRate) == Approx(0.1));
  CHECK(Q0(EkfCtrv::kZ, EkfCtrv::kZ) == Approx(0.001));
  CHECK(Q0(EkfCtrv::kZ, EkfCtrv::kVz) == Approx(0.015));
  CHECK(Q0(EkfCtrv::kVz, EkfCtrv::kVz) == Approx(0.3));
  const Mat Q90 = EkfCtrv::process_noise(state(0, 0, 0, 1, kPi / 2.0, 0, 0), dt, q);
  CHECK(Q90(EkfCtrv::kY, EkfCtrv::kY) == Approx(2.0 * 0.001 / 3.0));
  CHECK(Q90(EkfCtrv::kY, EkfCtrv::kV) == Approx(0.01));
  CHECK(Q90(EkfCtrv::kX, EkfCtrv::kX) == Approx(0.0).margin(1e-18));
  // Symmetric and positive semi-definite at any heading.
  const Mat Q = EkfCtrv::process_noise(state(0, 0, 0, 1, 2.2, 0, 0), dt, q);
  CHECK(max_abs(Q - Q.transpose()) == 0.0);
  CHECK(Eigen::SelfAdjointEigenSolver<Mat>(Q).eigenvalues().minCoeff() > -1e-15);
}

TEST_CASE("wrap_angle wraps into the half-open interval from -pi to pi") {
  CHECK(wrap_angle(0.0) == 0.0);
  CHECK(wrap_angle(1.0) == 1.0);
  CHECK(wrap_angle(kPi) == kPi);
  CHECK(wrap_angle(-kPi) == kPi);                       // -pi is outside the half-open interval
  CHECK(wrap_angle(7.0) == Approx(7.0 - 2.0 * kPi));    // 0.716815
  CHECK(wrap_angle(-7.0) == Approx(-7.0 + 2.0 * kPi));  // -0.716815
  CHECK(wrap_angle(1.5 * kPi) == Approx(-0.5 * kPi));
  CHECK(wrap_angle(-1.5 * kPi) == Approx(0.5 * kPi));
  CHECK(wrap_angle(100.0) == Approx(100.0 - 32.0 * kPi));  // 100 - 100.530965 = -0.530965
  CHECK(std::isnan(wrap_angle(std::numeric_limits<double>::quiet_NaN())));
  CHECK(std::isinf(wrap_angle(std::numeric_limits<double>::infinity())));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1000.0, 1000.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = u(rng);
    const double w = wrap_angle(a);
    CHECK(w > -kPi);
    CHECK(w <= kPi);
    const double turns = (a - w) / (2.0 * kPi);
    CHECK(std::abs(turns - std::round(turns)) < 1e-9);  // differs by whole turns only
  }
}

TEST_CASE("EkfCtrv difference wraps the yaw across +-pi and normalize wraps the state") {
  const Vec a = state(1, 2, 3, 4, 3.1, 0.5, 0.1);
  const Vec b = state(0.5, 1, 1, 3, -3.1, 0.25, -0.1);
  const Vec d = EkfCtrv::difference(a, b);
  // 3.1 - (-3.1) = 6.2, wrapped: 6.2 - 2 pi = -0.0831853
  CHECK(d[EkfCtrv::kYaw] == Approx(6.2 - 2.0 * kPi));
  CHECK(d[EkfCtrv::kX] == 0.5);
  CHECK(d[EkfCtrv::kZ] == 2.0);
  CHECK(d[EkfCtrv::kV] == 1.0);
  CHECK(d[EkfCtrv::kYawRate] == 0.25);
  CHECK(d[EkfCtrv::kVz] == Approx(0.2));
  CHECK(EkfCtrv::difference(b, a)[EkfCtrv::kYaw] == Approx(2.0 * kPi - 6.2));
  Vec n = state(0, 0, 0, 1, 4.0, 0, 0);
  EkfCtrv::normalize(n);
  CHECK(n[EkfCtrv::kYaw] == Approx(4.0 - 2.0 * kPi));
}

TEST_CASE("EkfCtrv velocity and its Jacobian") {
  const Vec x = state(0, 0, 0, 2.0, kPi / 6.0, 0.3, -1.0);
  // v (cos 30deg, sin 30deg) = (1.732051, 1), vz = -1
  const Eigen::Vector3d v = EkfCtrv::velocity(x);
  CHECK(v.x() == Approx(std::sqrt(3.0)));
  CHECK(v.y() == Approx(1.0));
  CHECK(v.z() == -1.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 50; ++i) {
    const Vec s = state(u(rng), u(rng), u(rng), std::abs(u(rng)) * 5, u(rng), u(rng), u(rng));
    const EkfCtrv::VelJac J = EkfCtrv::velocity_jacobian(s);
    EkfCtrv::VelJac N;
    for (int j = 0; j < EkfCtrv::kDim; ++j) {
      const double h = 1e-6;
      Vec sp = s, sm = s;
      sp[j] += h;
      sm[j] -= h;
      N.col(j) = (EkfCtrv::velocity(sp) - EkfCtrv::velocity(sm)) / (2 * h);
    }
    CHECK(max_abs(J - N) < 1e-8);
  }
}

TEST_CASE("EkfCtrv vertical velocity moves z only") {
  const Vec s = EkfCtrv::propagate(state(1, 2, 3, 0.0, 0.7, 0.5, -2.0), 0.5);
  CHECK(s[EkfCtrv::kZ] == Approx(2.0));  // 3 - 2 * 0.5
  CHECK(s[EkfCtrv::kX] == 1.0);          // no planar speed: x, y stay
  CHECK(s[EkfCtrv::kY] == 2.0);
  // And z is independent of the turn.
  const Vec t = EkfCtrv::propagate(state(1, 2, 3, 4.0, 0.7, 1.5, -2.0), 0.5);
  CHECK(t[EkfCtrv::kZ] == Approx(2.0));
}

TEST_CASE("EkfCtrv from_kinematics") {
  const Vec x = EkfCtrv::from_kinematics({1, 2, 3}, {3, 4, 1});
  CHECK(x[EkfCtrv::kV] == Approx(5.0));                     // hypot(3, 4)
  CHECK(x[EkfCtrv::kYaw] == Approx(std::atan2(4.0, 3.0)));  // 0.927295
  CHECK(x[EkfCtrv::kYawRate] == 0.0);
  CHECK(x[EkfCtrv::kVz] == 1.0);
  CHECK(EkfCtrv::position(x) == Eigen::Vector3d(1, 2, 3));
  CHECK((EkfCtrv::velocity(x) - Eigen::Vector3d(3, 4, 1)).norm() < 1e-14);
  const Vec still = EkfCtrv::from_kinematics({0, 0, 0}, {0, 0, 0.5});
  CHECK(still[EkfCtrv::kV] == 0.0);
  CHECK(still[EkfCtrv::kYaw] == 0.0);
}
