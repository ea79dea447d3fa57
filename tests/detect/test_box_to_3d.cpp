// Box to 3D: Euclidean clusters on hand-made clouds, the nearest cluster that fits the UAV, and
// the motion-compensated centre of a moving UAV's streak.
#include <catch2/catch.hpp>

#include "detect_test_clouds.hpp"
#include "uavtrack/detect/box_to_3d.hpp"

using namespace uavtrack;
using detect_test::add_box;

TEST_CASE("points closer than the tolerance join, small clusters are dropped, nearest first") {
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 60; ++i) pts.emplace_back(10.0F + 0.01F * i, 0.0F, 0.0F);  // a chain
  for (int i = 0; i < 60; ++i) pts.emplace_back(5.0F + 0.01F * i, 1.0F, 0.0F);   // nearer
  for (int i = 0; i < 10; ++i) pts.emplace_back(7.0F, -1.0F + 0.01F * i, 0.0F);  // too small
  pts.emplace_back(20.0F, 0.0F, 0.0F);
  const auto clusters = detect::euclidean_clusters(pts, detect::ClusterConfig{0.2, 50});
  REQUIRE(clusters.size() == 2);
  CHECK(clusters[0].centre.x() == Approx(5.295).margin(1e-3));
  CHECK(clusters[0].members.size() == 60);
  CHECK(clusters[1].centre.x() == Approx(10.295).margin(1e-3));
  // A gap wider than the tolerance splits a chain.
  std::vector<Eigen::Vector3f> split{{0, 0, 0}, {0.15F, 0, 0}, {0.5F, 0, 0}, {0.6F, 0, 0}};
  CHECK(detect::euclidean_clusters(split, detect::ClusterConfig{0.2, 1}).size() == 2);
  CHECK(detect::euclidean_clusters(split, detect::ClusterConfig{0.4, 1}).size() == 1);
}

TEST_CASE("the box's nearest cluster that fits the UAV is the detection") {
  std::mt19937 rng(7);
  std::vector<core::Point> pts;
  // In the same direction: a UAV-sized blob at 10 m and a wall piece behind it at 12 m.
  add_box(pts, rng, {10.0, -0.2, -0.1}, {10.3, 0.2, 0.1}, 200, 20);
  add_box(pts, rng, {12.0, -1.5, -1.0}, {12.1, 1.5, 1.0}, 2000, 100);
  const auto img = detect::build_range_image(pts, detect::RangeImageConfig{});
  detect::Box box;
  int u = 0, v = 0;
  REQUIRE(img.project(10.0F, 0.0F, 0.0F, u, v));
  box.rect = detect::PixelRect{u - 20, v - 20, 40, 40};
  box.score = 0.9F;
  const auto d = detect::box_to_detection(img, box, {}, {});
  REQUIRE(d);
  CHECK((d->position - Eigen::Vector3d(10.15, 0.0, 0.0)).norm() < 0.05);
  CHECK(d->score == Approx(0.9F));
  CHECK(d->cluster_points >= 50);

  // Only the wall in the box: it is too large to be the UAV.
  std::vector<core::Point> wall_only;
  add_box(wall_only, rng, {12.0, -1.5, -1.0}, {12.1, 1.5, 1.0}, 2000, 100);
  const auto img2 = detect::build_range_image(wall_only, detect::RangeImageConfig{});
  CHECK_FALSE(detect::box_to_detection(img2, box, {}, {}));
}

TEST_CASE("a moving UAV's streak gives its latest position and velocity") {
  std::vector<core::Point> pts;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  // 0.3 s at 5 m/s along y: a 1.5 m streak, longer than any UAV.
  const core::TimeNs t_end = 1'300'000'000;
  for (int i = 0; i < 300; ++i) {
    const double age = 0.3 * i / 300.0;
    const auto t = t_end - static_cast<core::TimeNs>(age * 1e9);
    pts.push_back(detect_test::point(10 + u(rng), -5.0 * age + u(rng), u(rng), 20, t));
  }
  const auto img = detect::build_range_image(pts, detect::RangeImageConfig{}, t_end);
  std::vector<std::uint32_t> all(img.points().size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  const auto d = detect::detection_from_cluster(img, all, detect::Box{}, {});
  REQUIRE(d);
  CHECK((d->position - Eigen::Vector3d(10, 0, 0)).norm() < 0.05);
  CHECK(d->velocity.y() == Approx(5.0).margin(0.2));
  CHECK(d->extent.y() < 0.4);
}
