#include <Eigen/QR>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "uavtrack/core/fusion.hpp"

using namespace uavtrack::core;

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// A random symmetric positive definite matrix with eigenvalues spread over about two decades.
Mat6 random_spd(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> log_eig(std::log(0.01), std::log(1.0));
  Mat6 A;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) A(r, c) = n(rng);
  const Eigen::HouseholderQR<Mat6> qr(A);
  const Mat6 Q = qr.householderQ();
  Vec6 eig;
  for (int i = 0; i < 6; ++i) eig[i] = std::exp(log_eig(rng));
  const Mat6 P = Q * eig.asDiagonal() * Q.transpose();
  return 0.5 * (P + P.transpose());
}

Vec6 random_vec(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec6 v;
  for (int i = 0; i < 6; ++i) v[i] = n(rng);
  return v;
}

double trace_at(const Mat6& Pa, const Mat6& Pb, double w) {
  return ici_covariance<6>(Pa.inverse(), Pb.inverse(), Pa, Pb, w).trace();
}

}  // namespace

TEST_CASE("ici_covariance is Pa at w = 0 and Pb at w = 1") {
  // S(0) = (Pa^-1 + Pb^-1 - Pb^-1)^-1 = Pa; S(1) = (Pa^-1 + Pb^-1 - Pa^-1)^-1 = Pb.
  std::mt19937_64 rng(1);
  for (int i = 0; i < 20; ++i) {
    const Mat6 Pa = random_spd(rng), Pb = random_spd(rng);
    const Mat6 Pa_inv = Pa.inverse(), Pb_inv = Pb.inverse();
    CHECK(max_abs(ici_covariance<6>(Pa_inv, Pb_inv, Pa, Pb, 0.0) - Pa) < 1e-8);
    CHECK(max_abs(ici_covariance<6>(Pa_inv, Pb_inv, Pa, Pb, 1.0) - Pb) < 1e-8);
  }
}

TEST_CASE("fuse_ici: omega within 0..1, trace no larger than either input, at the minimum") {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 100; ++i) {
    const Mat6 Pa = random_spd(rng), Pb = (i % 3 == 0 ? 10.0 : 1.0) * random_spd(rng);
    const Vec6 xa = random_vec(rng), xb = random_vec(rng);
    const Fused<6> f = fuse_ici<6>(xa, Pa, xb, Pb);
    INFO("trial " << i);
    CHECK(f.omega >= 0.0);
    CHECK(f.omega <= 1.0);
    REQUIRE(f.x.allFinite());
    CHECK(max_abs(f.P - f.P.transpose()) == 0.0);
    CHECK(Eigen::LLT<Mat6>(f.P).info() == Eigen::Success);
    // S(0) = Pa and S(1) = Pb, so the minimum over [0, 1] is at most the smaller trace.
    CHECK(f.P.trace() <= std::min(Pa.trace(), Pb.trace()) * (1.0 + 1e-6));
    // And omega is the minimiser: no point of a fine grid does better.
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 200; ++k) best = std::min(best, trace_at(Pa, Pb, k / 200.0));
    CHECK(f.P.trace() <= best * (1.0 + 1e-6));
    // The fused covariance is S(omega).
    CHECK(max_abs(f.P - ici_covariance<6>(Pa.inverse(), Pb.inverse(), Pa, Pb, f.omega)) < 1e-8);
  }
}

TEST_CASE("fuse_ici of identical inputs returns them, and equal means stay the mean") {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Mat6 P = random_spd(rng);
    const Vec6 x = random_vec(rng);
    // S(w) = (2 P^-1 - P^-1)^-1 = P for every w, and K + L = I.
    const Fused<6> f = fuse_ici<6>(x, P, x, P);
    CHECK(max_abs(f.x - x) < 1e-9);
    CHECK(max_abs(f.P - P) < 1e-9);
    // With different covariances the gains still sum to I: a common mean is kept.
    const Fused<6> g = fuse_ici<6>(x, P, x, random_spd(rng));
    CHECK(max_abs(g.x - x) < 1e-8);
  }
}

TEST_CASE("fuse_ici hand case: mirrored diagonal covariances") {
  // Pa = diag(1, 4), Pb = diag(4, 1): by symmetry omega = 0.5, M = 2.5 I, M^-1 = 0.4 I,
  // S^-1 = diag(1 + 0.25, 0.25 + 1) - 0.4 I = 0.85 I, S = 20/17 I = 1.176471 I.
  // K = S (Pa^-1 - 0.5 M^-1) = 20/17 diag(0.8, 0.05) = diag(16/17, 1/17), L = diag(1/17, 16/17).
  // xa = (0, 0), xb = (1, 1): x = (1/17, 16/17) = (0.058824, 0.941176).
  Mat2 Pa = Mat2::Zero(), Pb = Mat2::Zero();
  Pa.diagonal() << 1.0, 4.0;
  Pb.diagonal() << 4.0, 1.0;
  const Fused<2> f = fuse_ici<2>(Vec2(0.0, 0.0), Pa, Vec2(1.0, 1.0), Pb);
  CHECK(f.omega == Approx(0.5).margin(1e-4));
  CHECK(f.P(0, 0) == Approx(20.0 / 17.0).epsilon(1e-6));
  CHECK(f.P(1, 1) == Approx(20.0 / 17.0).epsilon(1e-6));
  CHECK(f.P(0, 1) == Approx(0.0).margin(1e-12));
  CHECK(f.x.x() == Approx(1.0 / 17.0).margin(1e-4));
  CHECK(f.x.y() == Approx(16.0 / 17.0).margin(1e-4));

  // One dimension: S(w) = 1 / (1/pa + 1/pb - 1/(w pa + (1-w) pb)) is monotone, so ICI keeps the
  // better input: pa = 1, pb = 3 gives omega -> 0, S -> 1, x -> xa.
  const Fused<1> g =
      fuse_ici<1>(Eigen::Matrix<double, 1, 1>(2.0), Eigen::Matrix<double, 1, 1>(1.0),
                  Eigen::Matrix<double, 1, 1>(5.0), Eigen::Matrix<double, 1, 1>(3.0));
  CHECK(g.omega < 1e-3);
  CHECK(g.P(0, 0) == Approx(1.0).epsilon(1e-3));
  CHECK(g.x(0) == Approx(2.0).epsilon(1e-3));
}

TEST_CASE("fuse_ici is consistent for correlated input errors (NEES Monte-Carlo)") {
  // Errors ea ~ N(0, Pa), eb ~ N(0, Pb) with correlation 0.5 between corresponding components:
  // ea = La z1, eb = Lb (0.5 z1 + sqrt(0.75) z2), La, Lb diagonal square roots.
  constexpr int N = 6, M = 2000;
  constexpr double rho = 0.5;
  Vec6 pa, pb;
  pa << 1.0, 2.0, 0.5, 1.0, 3.0, 1.0;
  pb << 2.0, 1.0, 1.0, 0.5, 1.0, 3.0;
  const Mat6 Pa = pa.asDiagonal(), Pb = pb.asDiagonal();
  const Vec6 la = pa.cwiseSqrt(), lb = pb.cwiseSqrt();
  std::mt19937_64 rng(20240601);
  double nees_ici = 0.0, nees_weighted = 0.0;
  for (int trial = 0; trial < M; ++trial) {
    const Vec6 truth = 10.0 * random_vec(rng);
    const Vec6 z1 = random_vec(rng), z2 = random_vec(rng);
    const Vec6 ea = la.cwiseProduct(z1);
    const Vec6 eb = lb.cwiseProduct(rho * z1 + std::sqrt(1.0 - rho * rho) * z2);
    const Fused<6> f = fuse_ici<6>(truth + ea, Pa, truth + eb, Pb);
    const Vec6 e = f.x - truth;
    nees_ici += e.dot(f.P.llt().solve(e));
    const Fused<6> w = fuse_weighted<6>(truth + ea, Pa, truth + eb, Pb);
    const Vec6 ew = w.x - truth;
    nees_weighted += ew.dot(w.P.llt().solve(ew));
  }
  nees_ici /= M;
  nees_weighted /= M;
  // For a consistent estimator M * mean NEES ~ chi2(M N): 99% two-sided interval of the mean.
  const boost::math::chi_squared_distribution<double> chi2(M * N);
  const double lower = boost::math::quantile(chi2, 0.005) / M;  // about 5.80
  const double upper = boost::math::quantile(chi2, 0.995) / M;  // about 6.20
  INFO("ICI mean NEES " << nees_ici << ", weighted " << nees_weighted << ", interval [" << lower
                        << ", " << upper << "]");
  CHECK(lower == Approx(5.80).margin(0.02));
  CHECK(upper == Approx(6.20).margin(0.02));
  // ICI is conservative: a mean NEES below the lower bound is acceptable, above the upper is not.
  CHECK(nees_ici <= upper);
  CHECK(nees_ici > 0.0);
  // The covariance-weighted mean assumes independent errors and is overconfident here.
  CHECK(nees_weighted > upper);
}

TEST_CASE("fuse_mean and fuse_weighted hand cases") {
  Mat2 Pa = Mat2::Zero(), Pb = Mat2::Zero();
  Pa.diagonal() << 4.0, 1.0;
  Pb.diagonal() << 2.0, 3.0;
  const Vec2 xa(1.0, 0.0), xb(3.0, 4.0);
  SECTION("mean") {
    const Fused<2> f = fuse_mean<2>(xa, Pa, xb, Pb);
    CHECK(f.x == Vec2(2.0, 2.0));  // (xa + xb) / 2
    // (Pa + Pb) / 4 = diag(6, 4) / 4 = diag(1.5, 1)
    CHECK(f.P(0, 0) == 1.5);
    CHECK(f.P(1, 1) == 1.0);
    CHECK(f.P(0, 1) == 0.0);
    CHECK(f.omega == 0.5);
  }
  SECTION("weighted") {
    const Fused<2> f = fuse_weighted<2>(xa, Pa, xb, Pb);
    // axis 0: P = 1 / (1/4 + 1/2) = 4/3, x = 4/3 (1/4 + 3/2) = 7/3
    // axis 1: P = 1 / (1 + 1/3) = 3/4, x = 3/4 (0 + 4/3) = 1
    CHECK(f.P(0, 0) == Approx(4.0 / 3.0));
    CHECK(f.P(1, 1) == Approx(0.75));
    CHECK(f.P(0, 1) == Approx(0.0).margin(1e-15));
    CHECK(f.x.x() == Approx(7.0 / 3.0));
    CHECK(f.x.y() == Approx(1.0));
    CHECK(f.omega == 0.5);
  }
}

TEST_CASE("fuse dispatches on the method") {
  std::mt19937_64 rng(4);
  const Mat6 Pa = random_spd(rng), Pb = random_spd(rng);
  const Vec6 xa = random_vec(rng), xb = random_vec(rng);
  const Fused<6> ici = fuse_ici<6>(xa, Pa, xb, Pb);
  const Fused<6> mean = fuse_mean<6>(xa, Pa, xb, Pb);
  const Fused<6> weighted = fuse_weighted<6>(xa, Pa, xb, Pb);
  const Fused<6> a = fuse<6>(FusionMethod::ici, xa, Pa, xb, Pb);
  const Fused<6> b = fuse<6>(FusionMethod::mean, xa, Pa, xb, Pb);
  const Fused<6> c = fuse<6>(FusionMethod::weighted, xa, Pa, xb, Pb);
  CHECK(a.x == ici.x);
  CHECK(a.P == ici.P);
  CHECK(a.omega == ici.omega);
  CHECK(b.x == mean.x);
  CHECK(b.P == mean.P);
  CHECK(c.x == weighted.x);
  CHECK(c.P == weighted.P);
  // The three differ on this input.
  CHECK(max_abs(a.x - b.x) > 1e-6);
  CHECK(max_abs(b.x - c.x) > 1e-6);
}
