#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "uavtrack/core/body_offset_fit.hpp"

using namespace uavtrack::core;

TEST_CASE("the offsets and the clock offset of biased estimates are recovered") {
  // A circle at 8-12 m, estimated 4.5 cm short along the line of sight and 2.5 cm low, on a clock
  // 30 ms ahead of the truth's, with 2 cm of noise.
  std::vector<TimedPosition> truth, est;
  const auto circle = [](double s) {
    return Eigen::Vector3d(10.0 + 2.0 * std::cos(0.8 * s), 2.0 * std::sin(0.8 * s), 0.5);
  };
  for (int i = 0; i <= 2000; ++i) {
    const TimeNs t = TimeNs{i} * 5'000'000;
    truth.push_back({t, circle(1e-9 * static_cast<double>(t))});
  }
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 0.02);
  const TimeNs clock = 30'000'000;
  for (int i = 20; i < 980; ++i) {
    const TimeNs t = TimeNs{i} * 10'000'000;
    const Eigen::Vector3d g = circle(1e-9 * static_cast<double>(t - clock));
    Eigen::Vector3d p = g - 0.045 * g.normalized() - Eigen::Vector3d(0, 0, 0.025);
    p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    est.push_back({t, p});
  }
  const auto f = fit_body_offset(est, truth);
  REQUIRE(f);
  CHECK(f->radial_m == Approx(0.045).margin(0.004));
  CHECK(f->vertical_m == Approx(0.025).margin(0.004));
  CHECK(std::abs(f->time_offset_ns - clock) < 2'000'000);
  CHECK(f->states > 900);
  CHECK(f->rmse_after_m < 0.04);  // the noise: 2 cm per axis
  CHECK(f->rmse_before_m > f->rmse_after_m + 0.02);
}

TEST_CASE("too few estimates inside the truth: nothing to fit") {
  const std::vector<TimedPosition> truth = {{0, {10, 0, 0}}, {1'000'000'000, {10, 1, 0}}};
  std::vector<TimedPosition> est;
  for (int i = 0; i < 5; ++i) est.push_back({TimeNs{i} * 10'000'000, {10, 0, 0}});
  CHECK_FALSE(fit_body_offset(est, truth));
  est.clear();
  for (int i = 0; i < 50; ++i)
    est.push_back({TimeNs{i} * 10'000'000, {20, 0, 0}});  // all 10 m away
  CHECK_FALSE(fit_body_offset(est, truth));
}
