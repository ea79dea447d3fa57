#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "uavtrack/core/rigid_fit.hpp"

using namespace uavtrack::core;

namespace {
RigidTransform known() {
  RigidTransform t;
  t.rotation = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation = {3.0, -2.0, 1.2};
  return t;
}
}  // namespace

TEST_CASE("the rigid fit recovers a known rotation and translation exactly") {
  const RigidTransform t = known();
  std::vector<Eigen::Vector3d> from, to;
  for (int i = 0; i < 50; ++i) {
    const double a = 0.3 * i;
    from.emplace_back(5.0 * std::cos(a), 5.0 * std::sin(a), 1.0 + 0.02 * i);  // a climbing circle
    to.push_back(t.apply(from.back()));
  }
  const auto fit = fit_rigid(from, to);
  REQUIRE(fit);
  CHECK_FALSE(fit->degenerate);
  CHECK((fit->transform.rotation - t.rotation).norm() < 1e-9);
  CHECK((fit->transform.translation - t.translation).norm() < 1e-9);
  CHECK(fit->rms_residual_m < 1e-9);
}

TEST_CASE("noise leaves the least-squares fit near the truth, a line is degenerate") {
  const RigidTransform t = known();
  std::vector<Eigen::Vector3d> from, to;
  std::uint32_t s = 7;
  const auto noise = [&s] {
    s = s * 1664525u + 1013904223u;
    return (static_cast<double>(s >> 8) / 16777216.0 - 0.5) * 0.02;  // +-1 cm
  };
  for (int i = 0; i < 400; ++i) {
    const double a = 0.05 * i;
    from.emplace_back(8.0 * std::sin(a), 4.0 * std::sin(2 * a), 1.5);  // a figure eight
    to.push_back(t.apply(from.back()) + Eigen::Vector3d(noise(), noise(), noise()));
  }
  const auto fit = fit_rigid(from, to);
  REQUIRE(fit);
  CHECK((fit->transform.translation - t.translation).norm() < 0.01);
  const Eigen::AngleAxisd err(fit->transform.rotation.transpose() * t.rotation);
  CHECK(std::abs(err.angle()) < 0.002);
  CHECK(fit->rms_residual_m == Approx(0.01).epsilon(0.3));  // sqrt(3) x 1 cm / sqrt(3)

  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(i, 2.0 * i, 0.0);
  const auto l = fit_rigid(line, line);
  REQUIRE(l);
  CHECK(l->degenerate);
  CHECK_FALSE(fit_rigid(std::span(line).first(2), std::span(line).first(2)));
}

TEST_CASE("a transform is parsed from x,y,z,qx,qy,qz,qw or a 4x4, and checked") {
  std::string error;
  auto t = parse_rigid_transform("1,2,3, 0,0,0.7071067811865476,0.7071067811865476", error);
  REQUIRE(t);
  CHECK(t->translation == Eigen::Vector3d(1, 2, 3));
  CHECK(t->apply(Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 3, 3)));
  t = parse_rigid_transform("0 -1 0 1  1 0 0 2  0 0 1 3  0 0 0 1", error);
  REQUIRE(t);
  CHECK(t->apply(Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 3, 3)));
  CHECK_FALSE(parse_rigid_transform("1,2,3", error));
  CHECK_THAT(error, Catch::Contains("expected 7 numbers") && Catch::Contains("found 3"));
  CHECK_FALSE(parse_rigid_transform("0,0,0, 0,0,0,2", error));
  CHECK_THAT(error, Catch::Contains("norm"));
  CHECK_FALSE(parse_rigid_transform("2 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1", error));
  CHECK_THAT(error, Catch::Contains("not a rigid transform"));
  CHECK_FALSE(parse_rigid_transform("a,b", error));
  CHECK_THAT(describe(known()),
             Catch::Contains("t = (3.000, -2.000, 1.200) m") && Catch::Contains("28.65) deg"));
}
