#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "uavtrack/core/uav_mode.hpp"

using namespace uavtrack::core;

namespace {

// Points gathered around centre: a UAV-sized blob at uav and a larger structure at other.
std::vector<GatheredPoint> gathered(const Eigen::Vector3d& centre, const Eigen::Vector3d& uav,
                                    int uav_points, const Eigen::Vector3d& other, int other_points,
                                    double other_half_m, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<GatheredPoint> out;
  const auto add = [&](const Eigen::Vector3d& c, double half) {
    const Eigen::Vector3d p = c + half * Eigen::Vector3d(u(rng), u(rng), u(rng));
    GatheredPoint g;
    g.point = Point{static_cast<float>(p.x()),
                    static_cast<float>(p.y()),
                    static_cast<float>(p.z()),
                    20,
                    0x10,
                    0};
    g.offset = (p - centre).cast<float>();
    out.push_back(g);
  };
  for (int i = 0; i < uav_points; ++i) add(uav, 0.12);
  for (int i = 0; i < other_points; ++i) add(other, other_half_m);
  return out;
}

}  // namespace

TEST_CASE("the UAV-sized mode near the prediction, not the mean with a pole beside it") {
  const Eigen::Vector3d centre(10.0, 0.0, 0.0), uav(10.05, 0.02, 0.0), pole(10.0, 0.6, 0.0);
  // A pole's 40 points 0.6 m away within the search sphere pull its mean half-way there.
  const auto pts = gathered(centre, uav, 40, pole, 40, 0.05, 1);
  WeightedMean all(centre);
  for (const auto& g : pts) all.add(g.point, g.weight, g.age_s);
  CHECK((all.mean() - uav).norm() > 0.25);
  const UavModeResult r = uav_mode(pts, centre, 0.25);
  CHECK(r.mean.count() == 40);
  CHECK((r.mean.mean() - uav).norm() < 0.05);
  CHECK_FALSE(r.started_at_nearest);
}

TEST_CASE("a prediction beside the UAV: the kernel moves onto it") {
  const Eigen::Vector3d centre(10.0, 0.0, 0.0), uav(10.0, 0.2, 0.1);
  const auto pts = gathered(centre, uav, 15, Eigen::Vector3d::Zero(), 0, 0.0, 2);
  const UavModeResult r = uav_mode(pts, centre, 0.25);
  CHECK(r.mean.count() == 15);
  CHECK((r.mean.mean() - uav).norm() < 0.05);
  CHECK(r.iterations >= 2);
}

TEST_CASE("nothing inside the kernel at the prediction: it starts at the nearest point") {
  const Eigen::Vector3d centre(10.0, 0.0, 0.0), uav(10.6, 0.0, 0.0), far(9.2, 0.0, 0.0);
  auto pts = gathered(centre, uav, 10, far, 10, 0.1, 3);
  const UavModeResult r = uav_mode(pts, centre, 0.25);
  CHECK(r.started_at_nearest);
  CHECK(r.mean.count() == 10);
  CHECK((r.mean.mean() - uav).norm() < 0.1);
}

TEST_CASE("no points: an empty measurement") {
  const UavModeResult r = uav_mode({}, Eigen::Vector3d(1, 2, 3), 0.25);
  CHECK(r.mean.count() == 0);
  CHECK(r.mean.mean() == Eigen::Vector3d(1, 2, 3));
}
