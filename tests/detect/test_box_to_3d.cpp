// Box to 3D: Euclidean clusters on hand-made clouds, the nearest cluster that fits the UAV, and
// the motion-compensated centre of a moving UAV's streak.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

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

namespace {
// The clusters by definition: every pair of points compared, components by union-find, each
// cluster's members ascending, clusters in the order of their first member, then by range.
std::vector<detect::Cluster> clusters_of_every_pair(const std::vector<Eigen::Vector3f>& pts,
                                                    const detect::ClusterConfig& c) {
  std::vector<std::size_t> parent(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const auto tol2 = static_cast<float>(c.tolerance_m * c.tolerance_m);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j)
      if ((pts[j] - pts[i]).squaredNorm() <= tol2) parent[root(j)] = root(i);
  std::vector<detect::Cluster> out;
  std::vector<int> cluster_of_root(pts.size(), -1);
  std::vector<std::vector<std::uint32_t>> members;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    int& k = cluster_of_root[root(i)];
    if (k < 0) {
      k = static_cast<int>(members.size());
      members.emplace_back();
    }
    members[static_cast<std::size_t>(k)].push_back(static_cast<std::uint32_t>(i));
  }
  for (auto& m : members) {
    if (static_cast<int>(m.size()) < c.min_points) continue;
    detect::Cluster cl;
    cl.members = m;
    cl.min = Eigen::Vector3d::Constant(1e300);
    cl.max = Eigen::Vector3d::Constant(-1e300);
    for (std::uint32_t i : m) {
      const Eigen::Vector3d p = pts[i].cast<double>();
      cl.centre += p;
      cl.min = cl.min.cwiseMin(p);
      cl.max = cl.max.cwiseMax(p);
    }
    cl.centre /= static_cast<double>(m.size());
    out.push_back(std::move(cl));
  }
  std::stable_sort(out.begin(), out.end(), [](const detect::Cluster& a, const detect::Cluster& b) {
    return a.range_m() < b.range_m();
  });
  return out;
}
}  // namespace

TEST_CASE("the clusters are those of comparing every pair of points, dense and sparse alike") {
  // Dense blobs (many points per tolerance cell, the ground near the sensor), chains that link
  // blobs across cells, and scattered points; every result compared exactly.
  for (const std::uint32_t seed : {1U, 2U, 3U, 4U, 5U, 6U}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0F, 1.0F);
    std::vector<Eigen::Vector3f> pts;
    for (int blob = 0; blob < 6; ++blob) {
      const Eigen::Vector3f c(3.0F * u(rng), 3.0F * u(rng), u(rng));
      const float spread = 0.05F + 0.3F * (u(rng) + 1.0F);
      for (int i = 0; i < 150; ++i)
        pts.push_back(c + spread * Eigen::Vector3f(u(rng), u(rng), u(rng)));
    }
    for (int i = 0; i < 300; ++i) pts.emplace_back(4.0F * u(rng), 4.0F * u(rng), u(rng));
    std::shuffle(pts.begin(), pts.end(), rng);
    for (const detect::ClusterConfig c :
         {detect::ClusterConfig{0.2, 1}, detect::ClusterConfig{0.2, 8},
          detect::ClusterConfig{0.6, 10}}) {
      INFO("seed " << seed << ", tolerance " << c.tolerance_m << ", min_points " << c.min_points);
      const auto got = detect::euclidean_clusters(pts, c);
      const auto want = clusters_of_every_pair(pts, c);
      REQUIRE(got.size() == want.size());
      CHECK(got.size() > 1);
      for (std::size_t k = 0; k < got.size(); ++k) {
        CHECK(got[k].members == want[k].members);
        CHECK(got[k].centre == want[k].centre);
        CHECK(got[k].min == want[k].min);
        CHECK(got[k].max == want[k].max);
      }
    }
  }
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
