#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "uavtrack/core/scan_window.hpp"

using namespace uavtrack::core;

namespace {

Point make_point(float x, float y, float z, TimeNs t = 0) {
  Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.t_ns = t;
  return p;
}

// A scan at time t with n valid points (n >= 1), all near (1, 1, 1).
std::vector<Point> valid_points(int n, TimeNs t) {
  std::vector<Point> pts;
  for (int i = 0; i < n; ++i)
    pts.push_back(make_point(1.0F + 0.01F * static_cast<float>(i), 1, 1, t));
  return pts;
}

}  // namespace

TEST_CASE("accept_point counts non-finite and no-return points") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  PointCounters c;
  CHECK(accept_point(make_point(1, 2, 3), c));
  CHECK(accept_point(make_point(0, 0, 0.001F), c));  // one coordinate non-zero: a real return
  CHECK(accept_point(make_point(-5, 0, 0), c));
  CHECK_FALSE(accept_point(make_point(nan, 0, 0), c));
  CHECK_FALSE(accept_point(make_point(0, nan, 1), c));
  CHECK_FALSE(accept_point(make_point(1, 1, inf), c));
  CHECK_FALSE(accept_point(make_point(-inf, 1, 1), c));
  CHECK_FALSE(accept_point(make_point(0, 0, 0), c));
  CHECK_FALSE(accept_point(make_point(-0.0F, 0, -0.0F), c));  // -0 == 0: still no return
  CHECK(c.accepted == 0);  // accept_point counts rejections; the window counts what it indexes
  CHECK(c.non_finite == 4);
  CHECK(c.no_return == 2);
}

TEST_CASE("ScanWindow capacity and age order") {
  ScanWindow w(4, 0.5);
  CHECK(w.capacity() == 4);
  CHECK(w.size() == 0);
  for (int k = 0; k < 3; ++k) {
    const std::vector<Point> pts = valid_points(k + 1, 1000 * k);
    w.push({1000 * k, pts});
    CHECK(w.size() == k + 1);
  }
  // Newest first: ages 0, 1, 2 are the scans pushed at t = 2000, 1000, 0 with 3, 2, 1 points.
  CHECK(w.at_age(0).t_ns == 2000);
  CHECK(w.at_age(1).t_ns == 1000);
  CHECK(w.at_age(2).t_ns == 0);
  CHECK(w.at_age(0).grid().size() == 3);
  CHECK(w.at_age(1).grid().size() == 2);
  CHECK(w.at_age(2).grid().size() == 1);
  CHECK(w.at_age(0).grid().cell_size() == 0.5);

  // A capacity below 1 is raised to 1.
  CHECK(ScanWindow(0).capacity() == 1);
  CHECK(ScanWindow(-3).capacity() == 1);
}

TEST_CASE("ScanWindow wraps around after more pushes than capacity") {
  ScanWindow w(3);
  for (int k = 0; k < 10; ++k) {
    const std::vector<Point> pts = valid_points(k + 1, 10 * k);
    w.push({10 * k, pts});
    CHECK(w.size() == std::min(k + 1, 3));
    // The newest min(k + 1, 3) scans, newest first, each with its own points.
    for (int age = 0; age < w.size(); ++age) {
      CHECK(w.at_age(age).t_ns == 10 * (k - age));
      CHECK(w.at_age(age).grid().size() == static_cast<std::size_t>(k - age + 1));
    }
  }
  // After 10 pushes into 3 slots: scans 9, 8, 7.
  CHECK(w.at_age(0).t_ns == 90);
  CHECK(w.at_age(2).t_ns == 70);

  ScanWindow one(1);
  for (int k = 0; k < 5; ++k) {
    const std::vector<Point> pts = valid_points(2, k);
    one.push({k, pts});
    CHECK(one.size() == 1);
    CHECK(one.at_age(0).t_ns == k);
  }
}

TEST_CASE("ScanWindow skips and counts invalid points") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  ScanWindow w(5);
  const std::vector<Point> pts = {make_point(1, 2, 3, 5),   make_point(nan, 2, 3, 5),
                                  make_point(0, 0, 0, 5),   make_point(4, 5, 6, 5),
                                  make_point(1, inf, 1, 5), make_point(0, 0, 0, 5),
                                  make_point(-1, -1, -1, 5)};
  w.push({100, pts});
  // 3 valid, 2 non-finite, 2 no-return.
  CHECK(w.counters().accepted == 3);
  CHECK(w.counters().non_finite == 2);
  CHECK(w.counters().no_return == 2);
  REQUIRE(w.size() == 1);
  CHECK(w.at_age(0).grid().size() == 3);
  for (const Point& p : w.at_age(0).grid().points()) {
    CHECK(std::isfinite(p.x));
    CHECK_FALSE((p.x == 0.0F && p.y == 0.0F && p.z == 0.0F));
  }
  // The kept points are found by a query; an all-invalid scan still enters the window, empty.
  int found = 0;
  w.at_age(0).grid().for_each_within({1.0, 2.0, 3.0}, 0.01, [&](const Point&) { ++found; });
  CHECK(found == 1);
  const std::vector<Point> bad = {make_point(nan, nan, nan), make_point(0, 0, 0)};
  w.push({200, bad});
  CHECK(w.size() == 2);
  CHECK(w.at_age(0).t_ns == 200);
  CHECK(w.at_age(0).grid().size() == 0);
  CHECK(w.counters().accepted == 3);  // counters accumulate over pushes: 3 + 0
  CHECK(w.counters().non_finite == 3);
  CHECK(w.counters().no_return == 3);
}

TEST_CASE("ScanWindow clear empties the window and it refills from scratch") {
  ScanWindow w(3);
  for (int k = 0; k < 5; ++k) {
    const std::vector<Point> pts = valid_points(4, k);
    w.push({k, pts});
  }
  REQUIRE(w.size() == 3);
  w.clear();
  CHECK(w.size() == 0);
  CHECK(w.capacity() == 3);
  const std::vector<Point> pts = valid_points(2, 77);
  w.push({77, pts});
  CHECK(w.size() == 1);
  CHECK(w.at_age(0).t_ns == 77);
  CHECK(w.at_age(0).grid().size() == 2);
  const std::vector<Point> more = valid_points(1, 78);
  w.push({78, more});
  CHECK(w.size() == 2);
  CHECK(w.at_age(0).t_ns == 78);
  CHECK(w.at_age(1).t_ns == 77);
}

TEST_CASE("with an index region only the points inside it are indexed, the rest counted") {
  ScanWindow w(3, 0.5);
  const std::vector<Point> pts = {make_point(1, 0, 0), make_point(9, 0, 0), make_point(0, 2.5F, 0),
                                  make_point(0, 0, 0)};
  const IndexRegion region{Eigen::Vector3d(0, 0, 0), 3.0};
  w.push({10, pts}, &region);
  CHECK(w.at_age(0).grid().size() == 2);
  CHECK(w.counters().accepted == 2);
  CHECK(w.counters().outside_region == 1);
  CHECK(w.counters().no_return == 1);
  w.push({20, pts});
  CHECK(w.at_age(0).grid().size() == 3);
}

TEST_CASE("a scan read only after later pushes holds its own points, indexed as at its push") {
  // Entries index their points when first read (or at the push): a scan left unread while later
  // scans reuse the window's buffers must still give its own points, in the order of a grid built
  // from them, the same either way.
  for (const bool on_push : {false, true}) {
    INFO("index_on_push " << on_push);
    ScanWindow w(3, 0.5, on_push);
    std::vector<std::vector<Point>> scans;
    for (int k = 0; k < 8; ++k) {
      std::vector<Point> pts;
      for (int i = 0; i < 40 + 13 * k; ++i)  // sizes differ: buffers reused and regrown
        pts.push_back(make_point(0.37F * static_cast<float>((i * 7 + k) % 23), 0.11F * k,
                                 0.05F * static_cast<float>(i % 5), 1000 * k + i));
      pts.push_back(make_point(0, 0, 0, 1000 * k + 99));  // no return: never indexed
      scans.push_back(pts);
      w.push({1000 * k, scans.back()});
      if (k == 4)
        CHECK(w.at_age(1).grid().size() == scans[3].size() - 1);  // read, then overwritten
    }
    for (int age = 0; age < w.size(); ++age) {
      const std::vector<Point>& pts = scans[static_cast<std::size_t>(7 - age)];
      ScanGrid direct(0.5);
      direct.build(std::span<const Point>(pts.data(), pts.size() - 1));
      const auto got = w.at_age(age).grid().points();
      const auto want = direct.points();
      INFO("age " << age);
      REQUIRE(got.size() == want.size());
      for (std::size_t i = 0; i < got.size(); ++i) {
        CHECK(got[i].x == want[i].x);
        CHECK(got[i].y == want[i].y);
        CHECK(got[i].z == want[i].z);
        CHECK(got[i].t_ns == want[i].t_ns);
      }
    }
  }
}
