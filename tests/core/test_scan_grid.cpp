#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "uavtrack/core/scan_grid.hpp"

using namespace uavtrack::core;

namespace {

// Each point carries a unique id in t_ns so that result sets can be compared.
std::vector<Point> random_cloud(std::mt19937_64& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Point> pts(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Point& p = pts[static_cast<std::size_t>(i)];
    p.x = static_cast<float>(u(rng));
    p.y = static_cast<float>(u(rng));
    p.z = static_cast<float>(u(rng));
    p.t_ns = i;
  }
  return pts;
}

// Points on a lattice of step `step` in [-k step, k step]^3: many lie exactly on cell borders.
std::vector<Point> lattice_cloud(int k, float step) {
  std::vector<Point> pts;
  TimeNs id = 0;
  for (int i = -k; i <= k; ++i)
    for (int j = -k; j <= k; ++j)
      for (int l = -k; l <= k; ++l) {
        Point p;
        p.x = static_cast<float>(i) * step;
        p.y = static_cast<float>(j) * step;
        p.z = static_cast<float>(l) * step;
        p.t_ns = id++;
        pts.push_back(p);
      }
  return pts;
}

// Same distance test as the product: double differences of the float coordinates.
std::vector<TimeNs> brute_force(const std::vector<Point>& pts, const Eigen::Vector3d& c, double r) {
  std::vector<TimeNs> ids;
  for (const Point& p : pts) {
    const double dx = p.x - c.x(), dy = p.y - c.y(), dz = p.z - c.z();
    if (dx * dx + dy * dy + dz * dz <= r * r) ids.push_back(p.t_ns);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<TimeNs> query(const ScanGrid& g, const Eigen::Vector3d& c, double r) {
  std::vector<TimeNs> ids;
  g.for_each_within(c, r, [&](const Point& p) { ids.push_back(p.t_ns); });
  std::sort(ids.begin(), ids.end());
  return ids;
}

int count_within(const ScanGrid& g, const Eigen::Vector3d& c, double r) {
  int n = 0;
  g.for_each_within(c, r, [&](const Point&) { ++n; });
  return n;
}

}  // namespace

TEST_CASE("ScanGrid radius queries equal a brute-force search on random clouds") {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> centre(-6.0, 6.0);
  const std::vector<Point> cloud = random_cloud(rng, 3000, -5.0, 5.0);
  int nonempty = 0;
  for (const double cell : {0.1, 0.37, 0.5, 2.0}) {
    ScanGrid g(cell);
    g.build(cloud);
    REQUIRE(g.size() == cloud.size());
    CHECK(g.cell_size() == cell);
    // Radii smaller than a cell, about a cell, and several cells.
    for (const double r : {0.05, 0.3, 1.0, 3.0}) {
      for (int q = 0; q < 40; ++q) {
        const Eigen::Vector3d c(centre(rng), centre(rng), centre(rng));
        const std::vector<TimeNs> expected = brute_force(cloud, c, r);
        if (!expected.empty()) ++nonempty;
        INFO("cell " << cell << " radius " << r << " centre " << c.transpose());
        CHECK(query(g, c, r) == expected);
      }
      // Centred on a cloud point: that point at least is found.
      const Point& p = cloud[static_cast<std::size_t>(rng() % cloud.size())];
      const Eigen::Vector3d on(p.x, p.y, p.z);
      const std::vector<TimeNs> expected = brute_force(cloud, on, r);
      CHECK(std::binary_search(expected.begin(), expected.end(), p.t_ns));
      CHECK(query(g, on, r) == expected);
    }
  }
  CHECK(nonempty > 100);  // the comparison is not vacuous
}

TEST_CASE("ScanGrid finds points exactly on cell borders and exactly at the radius") {
  // Lattice step 0.25 m in [-1.5, 1.5]^3: every coordinate is exact in float and double, and with
  // cells of 0.25 m or 0.5 m a third to all of the points lie on a cell border.
  const std::vector<Point> cloud = lattice_cloud(6, 0.25F);
  for (const double cell : {0.25, 0.5, 1.0}) {
    ScanGrid g(cell);
    g.build(cloud);
    for (const double r : {0.0, 0.25, 0.5, 0.75, 1.25}) {
      for (const Eigen::Vector3d& c :
           {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.5, -0.5, 0.25),
            Eigen::Vector3d(-1.0, -1.25, -0.75), Eigen::Vector3d(0.125, 0.375, -0.625),
            Eigen::Vector3d(1.5, 1.5, 1.5)}) {
        INFO("cell " << cell << " radius " << r << " centre " << c.transpose());
        CHECK(query(g, c, r) == brute_force(cloud, c, r));
      }
    }
  }
  // Hand count, cell 0.5: around (0.5, -0.5, 0.25) with r = 0.25 the lattice points at exactly
  // 0.25 m are the 6 axis neighbours, plus the centre itself: 7.
  ScanGrid g(0.5);
  g.build(cloud);
  CHECK(count_within(g, {0.5, -0.5, 0.25}, 0.25) == 7);
  // r = 0 finds only the coincident point.
  CHECK(count_within(g, {-1.0, 0.5, 1.5}, 0.0) == 1);
  // Between lattice points: (0.125, 0.125, 0.125) is sqrt(3) * 0.125 = 0.2165 m from its 8 nearest
  // neighbours; r = 0.22 finds exactly those 8, spread over 8 cells of 0.25 m.
  ScanGrid fine(0.25);
  fine.build(cloud);
  CHECK(count_within(fine, {0.125, 0.125, 0.125}, 0.22) == 8);
  CHECK(count_within(fine, {0.125, 0.125, 0.125}, 0.21) == 0);
}

TEST_CASE("ScanGrid handles negative coordinates around the origin") {
  // floor() indexing: -0.1 is in cell -1 and 0.1 in cell 0, yet both are 0.1 m from the origin.
  std::vector<Point> pts(4);
  pts[0].x = -0.1F;
  pts[1].x = 0.1F;
  pts[2].y = -0.49F;
  pts[3].z = -0.51F;
  for (TimeNs i = 0; i < 4; ++i) pts[static_cast<std::size_t>(i)].t_ns = i;
  ScanGrid g(0.5);
  g.build(pts);
  CHECK(query(g, {0.0, 0.0, 0.0}, 0.2) == std::vector<TimeNs>{0, 1});
  CHECK(query(g, {0.0, 0.0, 0.0}, 0.5) == std::vector<TimeNs>{0, 1, 2});
  CHECK(query(g, {0.0, 0.0, -0.4}, 0.2) == std::vector<TimeNs>{3});  // 0.11 m away, one cell down
}

TEST_CASE("ScanGrid empty and unbuilt grids find nothing") {
  ScanGrid unbuilt(0.5);
  CHECK(unbuilt.size() == 0);
  CHECK(count_within(unbuilt, {0.0, 0.0, 0.0}, 10.0) == 0);

  ScanGrid g(0.5);
  g.build({});
  CHECK(g.size() == 0);
  CHECK(g.points().empty());
  CHECK(count_within(g, {0.0, 0.0, 0.0}, 10.0) == 0);
}

TEST_CASE("ScanGrid rebuilt with a smaller and then a larger scan holds only the new scan") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> centre(-3.0, 3.0);
  const std::vector<Point> big = random_cloud(rng, 2000, -3.0, 3.0);
  std::vector<Point> small = random_cloud(rng, 50, -3.0, 3.0);
  for (Point& p : small) p.t_ns += 100000;  // ids distinct from the first scan's
  std::vector<Point> bigger = random_cloud(rng, 5000, -3.0, 3.0);
  for (Point& p : bigger) p.t_ns += 200000;

  ScanGrid g(0.4);
  const std::vector<Point>* const sequence[] = {&big, &small, &bigger, &small, &big};
  for (const std::vector<Point>* cloud : sequence) {
    g.build(*cloud);
    REQUIRE(g.size() == cloud->size());
    for (int q = 0; q < 30; ++q) {
      const Eigen::Vector3d c(centre(rng), centre(rng), centre(rng));
      for (const double r : {0.2, 1.5}) CHECK(query(g, c, r) == brute_force(*cloud, c, r));
    }
    // A query over the whole cloud returns every point of this scan and none of the others.
    CHECK(query(g, {0.0, 0.0, 0.0}, 10.0) == brute_force(*cloud, {0.0, 0.0, 0.0}, 10.0));
    CHECK(count_within(g, {0.0, 0.0, 0.0}, 10.0) == static_cast<int>(cloud->size()));
  }
  // points() holds a copy: the source may change after build.
  std::vector<Point> source = small;
  g.build(source);
  source.assign(source.size(), Point{});
  CHECK(query(g, {0.0, 0.0, 0.0}, 10.0) == brute_force(small, {0.0, 0.0, 0.0}, 10.0));
}

TEST_CASE("ScanGrid with a diverged centre or radius finds nothing and does not crash") {
  std::mt19937_64 rng(99);
  const std::vector<Point> cloud = random_cloud(rng, 500, -2.0, 2.0);
  ScanGrid g(0.5);
  g.build(cloud);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(count_within(g, {nan, 0.0, 0.0}, 1.0) == 0);
  CHECK(count_within(g, {0.0, 0.0, nan}, 1.0) == 0);
  CHECK(count_within(g, {inf, 0.0, 0.0}, 1.0) == 0);
  CHECK(count_within(g, {0.0, -inf, 0.0}, 1.0) == 0);
  CHECK(count_within(g, {1e300, 1e300, 1e300}, 1.0) == 0);
  CHECK(count_within(g, {-1e12, 0.0, 0.0}, 1.0) == 0);
  CHECK(count_within(g, {1e7, 0.0, 0.0}, 5.0) == 0);
  CHECK(count_within(g, {0.0, 0.0, 0.0}, nan) == 0);
  CHECK(count_within(g, {0.0, 0.0, 0.0}, inf) == 0);
  CHECK(count_within(g, {0.0, 0.0, 0.0}, -1.0) == 0);
  CHECK(count_within(g, {0.0, 0.0, 0.0}, 1e300) == 0);
  // The grid still answers normally afterwards.
  CHECK(query(g, {0.0, 0.0, 0.0}, 1.0) == brute_force(cloud, {0.0, 0.0, 0.0}, 1.0));
}

TEST_CASE("ScanGrid far-away cells whose packed keys alias are rejected by the distance test") {
  // Cell 0.5 m: x = -48576.25 is in cell floor(-97152.5) = -97153; adding 2^21 = 2097152 cells
  // gives cell 1999999, i.e. x in [999999.5, 1000000), the same packed key (21 bits per axis).
  std::vector<Point> pts(2);
  pts[0].x = -48576.25F;  // exact in float (ulp 2^-8 there)
  pts[0].t_ns = 0;
  pts[1].x = 999999.75F;  // exact in float (ulp 2^-4 there)
  pts[1].t_ns = 1;
  ScanGrid g(0.5);
  g.build(pts);
  CHECK(query(g, {999999.75, 0.0, 0.0}, 0.1) == std::vector<TimeNs>{1});
  CHECK(query(g, {-48576.25, 0.0, 0.0}, 0.1) == std::vector<TimeNs>{0});
  CHECK(query(g, {999999.6, 0.0, 0.0}, 0.05) == std::vector<TimeNs>{});  // aliased cell, 1e6 m off
}
