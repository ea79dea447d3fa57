#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "uavtrack/core/ekf_ctrv.hpp"
#include "uavtrack/core/gating.hpp"
#include "uavtrack/core/gaussian_filter.hpp"
#include "uavtrack/core/kf_cv.hpp"

using namespace uavtrack::core;

namespace {

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

template <typename Model>
Eigen::Matrix<double, 3, Model::kDim> numeric_measure_jacobian(const typename Model::Vec& x,
                                                               double tau) {
  Eigen::Matrix<double, 3, Model::kDim> H;
  for (int j = 0; j < Model::kDim; ++j) {
    const double h = 1e-6;
    typename Model::Vec xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    H.col(j) = (measure<Model>(xp, tau) - measure<Model>(xm, tau)) / (2 * h);
  }
  return H;
}

// Symmetric to rounding and positive definite.
template <typename Mat>
bool symmetric_positive_definite(const Mat& P) {
  if (max_abs(P - P.transpose()) > 1e-12 * max_abs(P)) return false;
  return Eigen::SelfAdjointEigenSolver<Mat>(P).eigenvalues().minCoeff() > 0.0;
}

// The update symmetrises P = (P + P^T) / 2 as its last step, so the result is exactly symmetric.
template <typename Mat>
bool exactly_symmetric(const Mat& P) {
  return max_abs(P - P.transpose()) == 0.0;
}

// Per axis: P = [[4, 2], [2, 3]] over (position, velocity).
Gaussian<KfCv> hand_kf() {
  Gaussian<KfCv> g;
  g.x << 0, 0, 0, 1, 1, 1;
  g.P.setZero();
  for (int i = 0; i < 3; ++i) {
    g.P(i, i) = 4.0;
    g.P(i, i + 3) = g.P(i + 3, i) = 2.0;
    g.P(i + 3, i + 3) = 3.0;
  }
  return g;
}

}  // namespace

TEST_CASE("measure is p - tau v for both models") {
  KfCv::Vec k;
  k << 1, 2, 3, 10, -20, 4;
  CHECK((measure<KfCv>(k, 0.0) - Eigen::Vector3d(1, 2, 3)).norm() == 0.0);
  // (1, 2, 3) - 0.05 (10, -20, 4) = (0.5, 3, 2.8)
  CHECK((measure<KfCv>(k, 0.05) - Eigen::Vector3d(0.5, 3.0, 2.8)).norm() < 1e-15);
  EkfCtrv::Vec e;
  e << 1, 2, 3, 10, std::numbers::pi / 2.0, 0.5, 4;  // heading +y at 10 m/s
  // (1, 2, 3) - 0.1 (0, 10, 4) = (1, 1, 2.6)
  CHECK((measure<EkfCtrv>(e, 0.1) - Eigen::Vector3d(1.0, 1.0, 2.6)).norm() < 1e-14);
}

TEST_CASE("measure_jacobian matches finite differences for both models") {
  std::mt19937_64 rng(31337);
  std::uniform_real_distribution<double> u(-5.0, 5.0), tau(0.0, 0.2);
  for (int i = 0; i < 50; ++i) {
    KfCv::Vec k;
    for (int j = 0; j < KfCv::kDim; ++j) k[j] = u(rng);
    EkfCtrv::Vec e;
    for (int j = 0; j < EkfCtrv::kDim; ++j) e[j] = u(rng);
    const double t = tau(rng);
    CHECK(max_abs(measure_jacobian<KfCv>(k, t) - numeric_measure_jacobian<KfCv>(k, t)) < 1e-8);
    CHECK(max_abs(measure_jacobian<EkfCtrv>(e, t) - numeric_measure_jacobian<EkfCtrv>(e, t)) <
          1e-8);
  }
  // Hand case for the KF: H = [I, -tau I].
  const Eigen::Matrix<double, 3, 6> H = measure_jacobian<KfCv>(KfCv::Vec::Zero(), 0.04);
  Eigen::Matrix<double, 3, 6> expected;
  expected << Eigen::Matrix3d::Identity(), -0.04 * Eigen::Matrix3d::Identity();
  CHECK(max_abs(H - expected) == 0.0);
}

TEST_CASE("update with tau = 0 equals the textbook Kalman update (hand case)") {
  Gaussian<KfCv> g = hand_kf();
  Measurement m;
  m.z = {1.0, -2.0, 0.5};
  m.R = Eigen::Matrix3d::Identity();
  m.tau_s = 0.0;
  const UpdateOutcome out = update(g, m, chi_square_gate(0.99, 3));
  REQUIRE(out.accepted);
  // S = 4 + 1 = 5 per axis; nis = (1 + 4 + 0.25) / 5 = 1.05
  CHECK(out.nis == Approx(1.05));
  // K = [4, 2] / 5 = [0.8, 0.4]: p = 0.8 z, v = 1 + 0.4 z
  KfCv::Vec expected_x;
  expected_x << 0.8, -1.6, 0.4, 1.4, 0.2, 1.2;
  CHECK(max_abs(g.x - expected_x) < 1e-14);
  // P+ = P - K S K^T: pp = 4 - 16/5 = 0.8, pv = 2 - 8/5 = 0.4, vv = 3 - 4/5 = 2.2
  for (int i = 0; i < 3; ++i) {
    CHECK(g.P(i, i) == Approx(0.8));
    CHECK(g.P(i, i + 3) == Approx(0.4));
    CHECK(g.P(i + 3, i) == Approx(0.4));
    CHECK(g.P(i + 3, i + 3) == Approx(2.2));
  }
  CHECK(g.P(0, 1) == Approx(0.0).margin(1e-15));
  CHECK(g.P(0, 4) == Approx(0.0).margin(1e-15));
  CHECK(symmetric_positive_definite(g.P));
}

TEST_CASE("Joseph-form update equals the textbook gain for random EKF cases with lag") {
  std::mt19937_64 rng(8675309);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> tau(0.0, 0.1);
  for (int trial = 0; trial < 50; ++trial) {
    Gaussian<EkfCtrv> g;
    for (int j = 0; j < EkfCtrv::kDim; ++j) g.x[j] = n(rng);
    g.x[EkfCtrv::kV] = 3.0 + std::abs(n(rng));
    EkfCtrv::Mat A;
    for (int r = 0; r < EkfCtrv::kDim; ++r)
      for (int c = 0; c < EkfCtrv::kDim; ++c) A(r, c) = n(rng);
    g.P = A * A.transpose() + 0.1 * EkfCtrv::Mat::Identity();
    Eigen::Matrix3d B;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) B(r, c) = 0.1 * n(rng);
    Measurement m;
    m.R = B * B.transpose() + 0.01 * Eigen::Matrix3d::Identity();
    m.tau_s = tau(rng);
    m.z = measure<EkfCtrv>(g.x, m.tau_s) + Eigen::Vector3d(n(rng), n(rng), n(rng)) * 0.5;

    // Textbook: S = H P H^T + R, K = P H^T S^-1, x += K y, P = (I - K H) P.
    const Eigen::Matrix<double, 3, 7> H = measure_jacobian<EkfCtrv>(g.x, m.tau_s);
    const Eigen::Matrix3d S = H * g.P * H.transpose() + m.R;
    const Eigen::Matrix<double, 7, 3> K = g.P * H.transpose() * S.inverse();
    const Eigen::Vector3d y = m.z - measure<EkfCtrv>(g.x, m.tau_s);
    EkfCtrv::Vec x = g.x + K * y;
    EkfCtrv::normalize(x);
    const EkfCtrv::Mat P = (EkfCtrv::Mat::Identity() - K * H) * g.P;
    const double nis = y.dot(S.inverse() * y);

    const UpdateOutcome out = update(g, m, 1e12);
    REQUIRE(out.accepted);
    CHECK(out.nis == Approx(nis).epsilon(1e-9));
    CHECK(max_abs(EkfCtrv::difference(g.x, x)) < 1e-9);
    CHECK(max_abs(g.P - P) < 1e-9 * (1.0 + max_abs(P)));
    CHECK(symmetric_positive_definite(g.P));
  }
}

TEST_CASE("update leaves the covariance exactly symmetric") {
  // A prior whose Joseph-form product is not symmetric to the last bit; the final symmetrisation
  // step must remove the asymmetry completely.
  std::mt19937_64 rng(99);
  std::normal_distribution<double> n(0.0, 1.0);
  int asymmetric = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Gaussian<EkfCtrv> g;
    for (int j = 0; j < EkfCtrv::kDim; ++j) g.x[j] = n(rng);
    EkfCtrv::Mat A;
    for (int r = 0; r < EkfCtrv::kDim; ++r)
      for (int c = 0; c < EkfCtrv::kDim; ++c) A(r, c) = n(rng);
    g.P = A * A.transpose() + 0.1 * EkfCtrv::Mat::Identity();
    g.P = 0.5 * (g.P + g.P.transpose()).eval();
    Measurement m;
    m.R = 0.01 * Eigen::Matrix3d::Identity();
    m.tau_s = 0.03;
    m.z = measure<EkfCtrv>(g.x, m.tau_s);
    REQUIRE(update(g, m, 1e12).accepted);
    if (!exactly_symmetric(g.P)) ++asymmetric;
  }
  CHECK(asymmetric == 0);
}

TEST_CASE("covariance stays symmetric positive definite over many precise updates") {
  // A turning target measured very precisely (R = 1e-8 I), with the lag changing every scan: a
  // poorly conditioned regime in which the covariance must stay symmetric positive definite.
  std::mt19937_64 rng(2718);
  std::normal_distribution<double> n(0.0, 1e-4);
  EkfCtrv::Vec truth;
  truth << 10, 5, 2, 4, 0.3, 0.5, 0.1;
  Gaussian<EkfCtrv> g;
  g.x = truth;
  g.x[EkfCtrv::kV] = 3.0;
  g.P = EkfCtrv::Mat::Identity();
  ProcessNoise q;
  int accepted = 0;
  for (int k = 0; k < 500; ++k) {
    truth = EkfCtrv::propagate(truth, 0.01);
    predict(g, 0.01, q);
    Measurement m;
    m.R = 1e-8 * Eigen::Matrix3d::Identity();
    m.tau_s = (k % 5) * 0.01;
    m.z = measure<EkfCtrv>(truth, m.tau_s) + Eigen::Vector3d(n(rng), n(rng), n(rng));
    if (update(g, m, 1e12).accepted) ++accepted;
    INFO("scan " << k);
    REQUIRE(g.P.allFinite());
    REQUIRE(symmetric_positive_definite(g.P));
  }
  CHECK(accepted == 500);
  CHECK((EkfCtrv::position(g.x) - EkfCtrv::position(truth)).norm() < 1e-3);
}

TEST_CASE("the gate rejects an outlier and leaves the state unchanged") {
  Gaussian<KfCv> g = hand_kf();
  const Gaussian<KfCv> before = g;
  Measurement m;
  m.z = {10.0, 0.0, 0.0};
  m.R = Eigen::Matrix3d::Identity();
  const double gate = chi_square_gate(0.99, 3);  // 11.345
  const UpdateOutcome out = update(g, m, gate);
  // y = (10, 0, 0), S = 5 I: nis = 100 / 5 = 20 > 11.345
  CHECK_FALSE(out.accepted);
  CHECK(out.nis == Approx(20.0));
  CHECK(g.x == before.x);
  CHECK(g.P == before.P);
  // The same measurement passes a wider gate.
  CHECK(update(g, m, 25.0).accepted);
}

TEST_CASE("update refuses non-finite measurements and leaves the state unchanged") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Gaussian<KfCv> g = hand_kf();
  const Gaussian<KfCv> before = g;
  Measurement m;
  m.z = {nan, 0.0, 0.0};
  CHECK_FALSE(update(g, m, 1e12).accepted);
  m.z = {std::numeric_limits<double>::infinity(), 0.0, 0.0};
  CHECK_FALSE(update(g, m, 1e12).accepted);
  m.z = {0.0, 0.0, 0.0};
  m.R(1, 1) = nan;
  CHECK_FALSE(update(g, m, 1e12).accepted);
  m.R = -10.0 * Eigen::Matrix3d::Identity();  // S = 4 - 10 < 0: not a covariance
  CHECK_FALSE(update(g, m, 1e12).accepted);
  CHECK(g.x == before.x);
  CHECK(g.P == before.P);
}

TEST_CASE("lag-aware measurement is unbiased for a constant-velocity target (Monte-Carlo)") {
  // The measurement is the target's position tau = 20 ms before the scan plus noise, as a window
  // average observes it. With h(x) = p - tau v the KF is unbiased; a filter that ignores the lag
  // (tau = 0) trails the target by v tau = (0.2, -0.1, 0.04) m.
  const Eigen::Vector3d p0(3.0, 4.0, 1.0), v(10.0, -5.0, 2.0);
  const double T = 0.01, tau = 0.02, sigma = 0.05;
  const int runs = 1000, scans = 100;
  std::mt19937_64 rng(123456789);
  std::normal_distribution<double> n(0.0, 1.0);
  ProcessNoise q;
  q.accel = 0.5;
  q.vertical_accel = 0.5;
  Eigen::Matrix<double, 6, 1> sum_aware = Eigen::Matrix<double, 6, 1>::Zero(),
                              sum2_aware = sum_aware, sum_naive = sum_aware;
  int refused = 0;
  for (int r = 0; r < runs; ++r) {
    Gaussian<KfCv> aware, naive;
    aware.P = Eigen::Matrix<double, 6, 1>(0.01, 0.01, 0.01, 9.0, 9.0, 9.0).asDiagonal();
    aware.x << p0 + 0.1 * Eigen::Vector3d(n(rng), n(rng), n(rng)),
        v + 3.0 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    naive = aware;
    for (int k = 1; k <= scans; ++k) {
      const double t = k * T;
      predict(aware, T, q);
      predict(naive, T, q);
      Measurement m;
      m.R = sigma * sigma * Eigen::Matrix3d::Identity();
      m.z = p0 + v * (t - tau) + sigma * Eigen::Vector3d(n(rng), n(rng), n(rng));
      m.tau_s = tau;
      if (!update(aware, m, 1e12).accepted) ++refused;
      m.tau_s = 0.0;
      if (!update(naive, m, 1e12).accepted) ++refused;
    }
    KfCv::Vec truth;
    truth << p0 + v * (scans * T), v;
    const KfCv::Vec e = aware.x - truth;
    sum_aware += e;
    sum2_aware += e.cwiseProduct(e);
    sum_naive += naive.x - truth;
  }
  CHECK(refused == 0);
  const Eigen::Matrix<double, 6, 1> mean = sum_aware / runs;
  const Eigen::Matrix<double, 6, 1> sd = (sum2_aware / runs - mean.cwiseProduct(mean)).cwiseSqrt();
  for (int i = 0; i < 6; ++i) {
    INFO("component " << i << " mean error " << mean[i] << " sd " << sd[i]);
    // Within 4 standard errors of zero.
    CHECK(std::abs(mean[i]) < 4.0 * sd[i] / std::sqrt(double(runs)));
  }
  CHECK(mean.head<3>().norm() < 0.01);  // well below the 0.23 m lag
  // The lag-blind filter is biased by about -v tau in position.
  const Eigen::Vector3d naive_bias = sum_naive.head<3>() / runs;
  CHECK(naive_bias.x() == Approx(-0.2).epsilon(0.2));
  CHECK(naive_bias.y() == Approx(0.1).epsilon(0.2));
  CHECK(naive_bias.z() == Approx(-0.04).epsilon(0.3));
}

TEST_CASE("kinematics maps the state covariance to position and velocity") {
  SECTION("KF: the covariance is the state covariance") {
    Gaussian<KfCv> g = hand_kf();
    const Kinematics k = kinematics(g);
    CHECK(k.position == Eigen::Vector3d(0, 0, 0));
    CHECK(k.velocity == Eigen::Vector3d(1, 1, 1));
    CHECK(max_abs(k.covariance - g.P) == 0.0);
  }
  SECTION("EKF heading +x") {
    Gaussian<EkfCtrv> g;
    g.x << 1, 2, 3, 2.0, 0.0, 0.4, -1.0;
    g.P = Eigen::Matrix<double, 7, 1>(1, 2, 3, 4, 5, 6, 7).asDiagonal();
    g.P(EkfCtrv::kX, EkfCtrv::kV) = g.P(EkfCtrv::kV, EkfCtrv::kX) = 0.5;
    const Kinematics k = kinematics(g);
    CHECK((k.position - Eigen::Vector3d(1, 2, 3)).norm() == 0.0);
    CHECK((k.velocity - Eigen::Vector3d(2, 0, -1)).norm() < 1e-15);
    // vx = v cos yaw: var = var(v) = 4; vy = v sin yaw: var = v^2 var(yaw) = 4 * 5 = 20;
    // vz: 7; cov(px, vx) = cov(x, v) cos 0 = 0.5; the turn rate does not enter.
    Eigen::Matrix<double, 6, 6> expected = Eigen::Matrix<double, 6, 6>::Zero();
    expected.diagonal() << 1, 2, 3, 4, 20, 7;
    expected(0, 3) = expected(3, 0) = 0.5;
    CHECK(max_abs(k.covariance - expected) < 1e-14);
  }
  SECTION("EKF heading +y") {
    Gaussian<EkfCtrv> g;
    g.x << 0, 0, 0, 2.0, std::numbers::pi / 2.0, 0.0, 0.0;
    g.P = Eigen::Matrix<double, 7, 1>(1, 2, 3, 4, 5, 6, 7).asDiagonal();
    const Kinematics k = kinematics(g);
    // vx = v cos yaw: var = v^2 sin^2 var(yaw) = 20; vy = v sin yaw: var = var(v) = 4
    CHECK(k.covariance(3, 3) == Approx(20.0));
    CHECK(k.covariance(4, 4) == Approx(4.0));
    CHECK(k.covariance(3, 4) == Approx(0.0).margin(1e-14));
    CHECK((k.velocity - Eigen::Vector3d(0, 2, 0)).norm() < 1e-15);
  }
}
