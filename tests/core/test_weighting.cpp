#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "uavtrack/core/weighting.hpp"

using namespace uavtrack::core;

namespace {

Point make_point(double x, double y, double z) {
  Point p;
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.z = static_cast<float>(z);
  return p;
}

bool names(const ConfigErrors& e, const std::string& parameter) {
  for (const ConfigError& err : e)
    if (err.parameter == parameter) return true;
  return false;
}

// Three points about the reference (100, 200, -50), offsets d1 = (1,0,0) w 1 age 0,
// d2 = (0,1,0) w 1 age 0.01, d3 = (1,1,2) w 2 age 0.02.
WeightedMean three_points() {
  WeightedMean m(Eigen::Vector3d(100.0, 200.0, -50.0));
  m.add(make_point(101, 200, -50), 1.0, 0.0);
  m.add(make_point(100, 201, -50), 1.0, 0.01);
  m.add(make_point(101, 201, -48), 2.0, 0.02);
  return m;
}

}  // namespace

TEST_CASE("exponential_weight is exp(-gamma age) (Eq. 1)") {
  CHECK(exponential_weight(10.0, 0.0) == 1.0);
  CHECK(exponential_weight(10.0, 0.05) == Approx(0.6065306597126334));  // e^-0.5
  CHECK(exponential_weight(10.0, 0.1) == Approx(0.36787944117144233));  // e^-1
  CHECK(exponential_weight(2.0, 1.5) == Approx(0.049787068367863944));  // e^-3
  CHECK(exponential_weight(0.0, 123.0) == 1.0);                         // gamma 0: no decay
}

TEST_CASE("decay_weight for none, linear and exponential decay") {
  WeightingConfig c;
  SECTION("none") {
    c.decay = Decay::none;
    CHECK(decay_weight(c, 0.0, 0.1) == 1.0);
    CHECK(decay_weight(c, 0.5, 0.1) == 1.0);
    CHECK(decay_weight(c, -1.0, 0.1) == 1.0);
  }
  SECTION("linear") {
    c.decay = Decay::linear;
    CHECK(decay_weight(c, 0.0, 0.1) == 1.0);
    CHECK(decay_weight(c, 0.025, 0.1) == Approx(0.75));             // 1 - 0.025 / 0.1
    CHECK(decay_weight(c, 0.05, 0.1) == Approx(0.5));               // 1 - 0.05 / 0.1
    CHECK(decay_weight(c, 0.1, 0.1) == Approx(0.0).margin(1e-15));  // at the horizon
    CHECK(decay_weight(c, 0.3, 0.1) == 0.0);    // beyond the horizon: 0, not negative
    CHECK(decay_weight(c, -0.05, 0.1) == 1.0);  // negative age clamped to 0
    CHECK(decay_weight(c, 0.05, 0.0) == 1.0);   // no horizon: no decay
    CHECK(decay_weight(c, 0.05, -1.0) == 1.0);
  }
  SECTION("exponential") {
    c.decay = Decay::exponential;
    c.gamma_per_s = 20.0;
    CHECK(decay_weight(c, 0.0, 0.1) == 1.0);
    CHECK(decay_weight(c, 0.05, 0.1) == Approx(0.36787944117144233));    // e^(-20 * 0.05)
    CHECK(decay_weight(c, 0.5, 0.1) == Approx(4.5399929762484854e-05));  // e^-10, horizon unused
    CHECK(decay_weight(c, -0.05, 0.1) == 1.0);  // negative age clamped: never above 1
  }
}

TEST_CASE("WeightedMean on a small hand case") {
  const WeightedMean m = three_points();
  CHECK(m.count() == 3);
  CHECK(m.weight_sum() == Approx(4.0));  // 1 + 1 + 2
  // (sum w)^2 / sum w^2 = 16 / (1 + 1 + 4) = 8/3
  CHECK(m.effective_count() == Approx(8.0 / 3.0));
  // offset mean (1*d1 + 1*d2 + 2*d3) / 4 = (3, 3, 4) / 4
  const Eigen::Vector3d mean = m.mean();
  CHECK(mean.x() == Approx(100.75));
  CHECK(mean.y() == Approx(200.75));
  CHECK(mean.z() == Approx(-49.0));
  // E[d d^T] = [[3,2,4],[2,3,4],[4,4,8]] / 4; minus m m^T with m = (0.75, 0.75, 1):
  // [[0.1875, -0.0625, 0.25], [-0.0625, 0.1875, 0.25], [0.25, 0.25, 1]]
  const Eigen::Matrix3d C = m.covariance();
  Eigen::Matrix3d expected;
  expected << 0.1875, -0.0625, 0.25, -0.0625, 0.1875, 0.25, 0.25, 0.25, 1.0;
  CHECK((C - expected).cwiseAbs().maxCoeff() < 1e-12);
  // (1*0 + 1*0.01 + 2*0.02) / 4 = 0.0125
  CHECK(m.mean_age_s() == Approx(0.0125));
}

TEST_CASE(
    "WeightedMean ignores non-positive and NaN weights, and its empty mean is the reference") {
  WeightedMean m(Eigen::Vector3d(1.0, 2.0, 3.0));
  CHECK(m.count() == 0);
  CHECK(m.weight_sum() == 0.0);
  CHECK(m.effective_count() == 0.0);
  CHECK(m.mean_age_s() == 0.0);
  CHECK(m.mean() == Eigen::Vector3d(1.0, 2.0, 3.0));
  CHECK(m.covariance() == Eigen::Matrix3d::Zero());
  m.add(make_point(9, 9, 9), 0.0, 0.0);
  m.add(make_point(9, 9, 9), -1.0, 0.0);
  m.add(make_point(9, 9, 9), std::numeric_limits<double>::quiet_NaN(), 0.0);
  CHECK(m.count() == 0);
  CHECK(m.mean() == Eigen::Vector3d(1.0, 2.0, 3.0));
  // Equal weights: the effective count is the count, 3; the mean of x = 1, 2, 6 is 3.
  WeightedMean e;
  e.add(make_point(1, 0, 0), 0.5, 0.0);
  e.add(make_point(2, 0, 0), 0.5, 0.0);
  e.add(make_point(6, 0, 0), 0.5, 0.0);
  CHECK(e.effective_count() == Approx(3.0));
  CHECK(e.mean().x() == Approx(3.0));
  // variance (4 + 1 + 9) / 3 = 14/3
  CHECK(e.covariance()(0, 0) == Approx(14.0 / 3.0));
}

TEST_CASE("make_measurement with the fixed noise model") {
  MeasurementNoiseConfig c;
  c.model = NoiseModel::fixed;
  c.fixed_sigma_m = 0.05;
  const Measurement m = make_measurement(three_points(), c);
  CHECK(m.z.x() == Approx(100.75));
  CHECK(m.z.y() == Approx(200.75));
  CHECK(m.z.z() == Approx(-49.0));
  CHECK(m.tau_s == Approx(0.0125));
  CHECK(m.points == 3);
  // R = 0.05^2 I = 0.0025 I
  CHECK((m.R - 0.0025 * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("make_measurement with the spread noise model") {
  MeasurementNoiseConfig c;
  c.model = NoiseModel::spread;
  c.floor_sigma_m = 0.01;
  c.point_sigma_m = 0.12;
  c.prior_points = 3.0;
  SECTION("three weighted points") {
    const Measurement m = make_measurement(three_points(), c);
    // n = 8/3, s2 = 0.0144: spread = (n C + 3 s2 I) / (n + 3) = (8 C + 0.1296 I) / 17;
    // R = spread / n + 0.0001 I = 3 C / 17 + (0.0486 / 17 + 0.0001) I.
    // diagonal x,y: 3 * 0.1875 / 17 + 0.0486 / 17 + 0.0001 = 0.6111 / 17 + 0.0001 = 0.0360470588
    CHECK(m.R(0, 0) == Approx(0.036047058823529));
    CHECK(m.R(1, 1) == Approx(0.036047058823529));
    // diagonal z: 3 / 17 + 0.0486 / 17 + 0.0001 = 3.0486 / 17 + 0.0001 = 0.1794294118
    CHECK(m.R(2, 2) == Approx(0.179429411764706));
    // off-diagonal: 3 * (-0.0625) / 17 = -0.0110294118, 3 * 0.25 / 17 = 0.0441176471
    CHECK(m.R(0, 1) == Approx(-0.011029411764706));
    CHECK(m.R(1, 0) == Approx(-0.011029411764706));
    CHECK(m.R(0, 2) == Approx(0.044117647058824));
    CHECK(m.R(1, 2) == Approx(0.044117647058824));
    CHECK(m.tau_s == Approx(0.0125));
    CHECK(m.points == 3);
  }
  SECTION("one point: the prior spread alone") {
    WeightedMean one;
    one.add(make_point(5, 6, 7), 0.3, 0.004);
    const Measurement m = make_measurement(one, c);
    // n = 1, C = 0: spread = 3 * 0.0144 / 4 = 0.0108; R = 0.0108 + 0.0001 = 0.0109 I
    CHECK((m.R - 0.0109 * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-14);
    CHECK(m.z.x() == Approx(5.0));
    CHECK(m.tau_s == Approx(0.004));
    CHECK(m.points == 1);
  }
  SECTION("no prior: the observed spread over the effective count") {
    c.prior_points = 0.0;
    const Measurement m = make_measurement(three_points(), c);
    // spread = C; R = C / (8/3) + 0.0001 I: R(2,2) = 3/8 + 0.0001 = 0.3751
    CHECK(m.R(2, 2) == Approx(0.3751));
    CHECK(m.R(0, 1) == Approx(-0.0625 * 3.0 / 8.0));  // -0.0234375
  }
  SECTION("no points: R is the prior plus the floor, finite") {
    c.prior_points = 3.0;
    const Measurement m = make_measurement(WeightedMean(), c);
    CHECK(m.points == 0);
    CHECK(m.R.allFinite());
    CHECK(m.R(0, 0) == Approx(0.0109));  // n clamped to 1, as for one point
  }
}

TEST_CASE("validate of the weighting and noise configs names the parameter") {
  CHECK(validate(WeightingConfig{}).empty());
  CHECK(validate(MeasurementNoiseConfig{}).empty());

  WeightingConfig w;
  w.gamma_per_s = -1.0;
  ConfigErrors e = validate(w);
  REQUIRE(e.size() == 1);
  CHECK(e[0].parameter == "weighting.gamma_per_s");
  CHECK(e[0].allowed == "[0, 1000]");
  w.gamma_per_s = std::numeric_limits<double>::quiet_NaN();
  e = validate(w, "ast.weighting");
  REQUIRE(e.size() == 1);
  CHECK(e[0].parameter == "ast.weighting.gamma_per_s");

  MeasurementNoiseConfig n;
  n.fixed_sigma_m = 0.0;
  n.floor_sigma_m = 11.0;
  n.point_sigma_m = std::numeric_limits<double>::infinity();
  n.prior_points = -1.0;
  e = validate(n);
  CHECK(e.size() == 4);
  CHECK(names(e, "noise.fixed_sigma_m"));
  CHECK(names(e, "noise.floor_sigma_m"));
  CHECK(names(e, "noise.point_sigma_m"));
  CHECK(names(e, "noise.prior_points"));
}
