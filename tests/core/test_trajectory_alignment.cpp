#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "uavtrack/core/trajectory_alignment.hpp"

using namespace uavtrack::core;

namespace {
// A figure eight with changing speed, 200 Hz, on the truth's clock (world frame).
std::vector<TimedPosition> truth_world() {
  std::vector<TimedPosition> t;
  for (int i = 0; i <= 2000; ++i) {
    const double s = 0.005 * i;
    const double a = 0.6 * s + 0.05 * s * s;
    t.push_back(
        {1'000'000'000 + i * 5'000'000LL,
         Eigen::Vector3d(8.0 * std::sin(a), 4.0 * std::sin(2 * a), 1.5 + 0.2 * std::sin(s))});
  }
  return t;
}
}  // namespace

TEST_CASE("estimates of the truth on another clock and frame give back offset and transform") {
  const auto world = truth_world();
  RigidTransform w2s;
  w2s.rotation = Eigen::AngleAxisd(-0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w2s.translation = {10.0, 1.0, -0.5};
  const TimeNs offset = 123'456'000;  // sensor time = truth time + offset
  const auto sensor = transform_truth(world, offset, w2s);
  std::vector<TimedPosition> estimates;
  for (TimeNs t = sensor.front().t_ns + 500'000'000; t < sensor.back().t_ns - 500'000'000;
       t += 10'000'000)
    estimates.push_back({t, *interpolate(sensor, t)});

  const auto fit = fit_truth_to_estimates(estimates, world, offset);
  REQUIRE(fit);
  CHECK((fit->transform.translation - w2s.translation).norm() < 1e-6);
  CHECK((fit->transform.rotation - w2s.rotation).norm() < 1e-6);

  OffsetSearch search;
  search.guess_ns = 0;
  const auto found = estimate_clock_offset(estimates, world, search);
  REQUIRE(found);
  CHECK(std::abs(*found - offset) < 200'000);  // 0.2 ms
  // Outside the estimates nothing pairs: no fit.
  CHECK_FALSE(fit_truth_to_estimates(estimates, world, 1'000'000'000'000));
}
