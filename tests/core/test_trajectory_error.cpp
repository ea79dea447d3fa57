#include <catch2/catch.hpp>
#include <limits>
#include <vector>

#include "uavtrack/core/trajectory_error.hpp"

using namespace uavtrack::core;

namespace {
constexpr TimeNs kMs = 1'000'000;
std::vector<TimedPosition> line(int n, TimeNs step, double offset_m) {
  std::vector<TimedPosition> v;
  for (int i = 0; i < n; ++i) v.push_back({i * step, {0.01 * i + offset_m, 0.0, 0.0}});
  return v;
}
}  // namespace

TEST_CASE("truth is interpolated linearly and not extrapolated") {
  const std::vector<TimedPosition> truth = {{0, {0, 0, 0}}, {10 * kMs, {1, 2, 0}}};
  CHECK(interpolate(truth, 5 * kMs)->isApprox(Eigen::Vector3d(0.5, 1.0, 0.0)));
  CHECK(interpolate(truth, 0)->isApprox(Eigen::Vector3d::Zero()));
  CHECK(interpolate(truth, 10 * kMs)->isApprox(Eigen::Vector3d(1, 2, 0)));
  CHECK_FALSE(interpolate(truth, -1));
  CHECK_FALSE(interpolate(truth, 10 * kMs + 1));
  CHECK_FALSE(interpolate({}, 0));
}

TEST_CASE("RMSE of a constant offset is the offset, estimates between truth samples interpolate") {
  const auto truth = line(101, 10 * kMs, 0.0);  // 1 s at 100 Hz
  std::vector<TimedPosition> est;
  for (int i = 0; i < 100; ++i) {
    // Half-way between truth samples, 3 cm off in y: truth x there is 0.01 i + 0.005.
    est.push_back({i * 10 * kMs + 5 * kMs, {0.01 * i + 0.005, 0.03, 0.0}});
  }
  const TrackError e = evaluate(est, truth);
  CHECK(e.rmse_m == Approx(0.03));
  CHECK(e.max_error_m == Approx(0.03));
  CHECK(e.matched == 100);
  CHECK(e.completeness == Approx(1.0));
  CHECK_FALSE(e.not_available());
}

TEST_CASE("the N/A rule: diverged above 1 m, incomplete below 90 percent") {
  const auto truth = line(101, 10 * kMs, 0.0);
  auto est = line(101, 10 * kMs, 0.0);
  est[50].p.x() += 1.5;  // one wild state
  TrackError e = evaluate(est, truth);
  CHECK(e.diverged);
  CHECK(e.not_available());
  // RMSE with one 1.5 m error among 101: sqrt(1.5^2 / 101) = 0.1493
  CHECK(e.rmse_m == Approx(0.14926).epsilon(1e-3));

  const auto few = line(80, 10 * kMs, 0.0);  // states for 0.79 s of 1 s
  e = evaluate(few, truth);
  CHECK(e.completeness == Approx(0.80));
  CHECK(e.incomplete);
  const auto enough = line(95, 10 * kMs, 0.0);
  CHECK_FALSE(evaluate(enough, truth).incomplete);
  CHECK(describe(ErrorRule{}).find("1.00 m") != std::string::npos);
}

TEST_CASE("estimates outside the truth's span are not matched, a non-finite one diverges") {
  const auto truth = line(101, 10 * kMs, 0.0);  // 0-1 s
  std::vector<TimedPosition> est;
  // Errors 0.03 and 0.04 m alternating: RMSE sqrt((0.03^2 + 0.04^2) / 2) = 0.035355
  for (int i = 0; i < 100; ++i) est.push_back({i * 10 * kMs, {0.01 * i, i % 2 ? 0.04 : 0.03, 0.0}});
  est.push_back({-5 * kMs, {50.0, 0.0, 0.0}});    // before the truth: ignored
  est.push_back({1200 * kMs, {50.0, 0.0, 0.0}});  // after it: ignored
  TrackError e = evaluate(est, truth);
  CHECK(e.matched == 100);
  CHECK(e.rmse_m == Approx(0.0353553).epsilon(1e-4));
  CHECK(e.max_error_m == Approx(0.04));
  CHECK_FALSE(e.not_available());
  est[10].p.x() = std::numeric_limits<double>::quiet_NaN();
  e = evaluate(est, truth);
  CHECK(e.diverged);
}

TEST_CASE("the error splits along the line of sight: radial, horizontal-tangential, vertical") {
  // The UAV 10 m ahead and 10 m to the left, at the sensor's height; the estimate 5 cm short of
  // it along the line of sight, 2 cm to the left of the line and 1 cm high.
  const Eigen::Vector3d radial = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d left = Eigen::Vector3d(-1, 1, 0).normalized();
  const Eigen::Vector3d p(10, 10, 0);
  const std::vector<TimedPosition> truth = {{0, p}, {100 * kMs, p}};
  std::vector<TimedPosition> est;
  for (int i = 0; i < 10; ++i) {
    const double sign = i % 2 == 0 ? 1.0 : -1.0;  // the vertical error alternates: mean 0
    est.push_back(
        {i * 10 * kMs, p - 0.05 * radial + 0.02 * left + sign * 0.01 * Eigen::Vector3d::UnitZ()});
  }
  const TrackError e = evaluate(est, truth);
  CHECK(e.components.mean.x() == Approx(-0.05));
  CHECK(e.components.mean.y() == Approx(0.02));
  CHECK(e.components.mean.z() == Approx(0.0).margin(1e-12));
  CHECK(e.components.rms.x() == Approx(0.05));
  CHECK(e.components.rms.y() == Approx(0.02));
  CHECK(e.components.rms.z() == Approx(0.01));
  CHECK(e.components.rms.norm() == Approx(e.rmse_m));
}

TEST_CASE("line-of-sight axes are orthonormal, also straight above the sensor") {
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(5, -3, 2), Eigen::Vector3d(0, 0, 7),
                                   Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-4, 0, -1)}) {
    INFO(p.transpose());
    const Eigen::Matrix3d a = line_of_sight_axes(p);
    CHECK((a * a.transpose()).isApprox(Eigen::Matrix3d::Identity()));
    CHECK(a.determinant() == Approx(1.0));
    if (p.norm() > 0) CHECK(a.row(0).transpose().isApprox(p.normalized()));
    CHECK(a(1, 2) == Approx(0.0).margin(1e-12));  // tangential is horizontal
  }
}
