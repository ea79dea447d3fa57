#include <catch2/catch.hpp>
#include <vector>

#include "uavtrack/core/gather.hpp"

using namespace uavtrack::core;

namespace {

constexpr TimeNs kT0 = 1'000'000'000;   // 1.00 s
constexpr TimeNs kPeriod = 10'000'000;  // 10 ms between scans

Point make_point(float x, float y, float z, TimeNs t) {
  Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.t_ns = t;
  return p;
}

// Four scans at 1.00, 1.01, 1.02, 1.03 s. Scan k holds a point near a static target at
// (5, 0, 0.01 k) and a clutter point 0.5 m away at (5.5, 0, 0); each point has the scan's time.
ScanWindow static_window() {
  ScanWindow w(10, 0.5);
  for (int k = 0; k < 4; ++k) {
    const TimeNs t = kT0 + k * kPeriod;
    const std::vector<Point> pts = {make_point(5.0F, 0.0F, 0.01F * static_cast<float>(k), t),
                                    make_point(5.5F, 0.0F, 0.0F, t)};
    w.push({t, pts});
  }
  return w;
}

GatherQuery static_query(int scans) {
  GatherQuery q;
  q.centre = {5.0, 0.0, 0.0};
  q.velocity = Eigen::Vector3d::Zero();
  q.radius_m = 0.1;
  q.scans = scans;
  q.t_scan = kT0 + 3 * kPeriod;  // the newest scan
  q.horizon_s = 0.04;
  return q;
}

}  // namespace

TEST_CASE("gather takes only the newest scans and only points within the radius") {
  const ScanWindow w = static_window();
  WeightingConfig none;
  none.decay = Decay::none;

  // Two newest scans (k = 3, 2): their near points only, z = 0.03 and 0.02.
  WeightedMean m = gather(w, static_query(2), none);
  CHECK(m.count() == 2);
  CHECK(m.weight_sum() == Approx(2.0));
  CHECK(m.mean().x() == Approx(5.0));
  CHECK(m.mean().z() == Approx(0.025));    // (0.03 + 0.02) / 2
  CHECK(m.mean_age_s() == Approx(0.005));  // (0 + 0.01) / 2

  m = gather(w, static_query(1), none);
  CHECK(m.count() == 1);
  CHECK(m.mean().z() == Approx(0.03));

  m = gather(w, static_query(4), none);
  CHECK(m.count() == 4);
  CHECK(m.mean().z() == Approx(0.015));    // (0 + 0.01 + 0.02 + 0.03) / 4
  CHECK(m.mean_age_s() == Approx(0.015));  // (0 + 0.01 + 0.02 + 0.03) / 4

  // More scans than the window holds: all four; none at all: nothing.
  CHECK(gather(w, static_query(10), none).count() == 4);
  CHECK(gather(w, static_query(0), none).count() == 0);

  // A radius reaching the clutter (0.5 m away) gathers it too: 2 scans x 2 points.
  GatherQuery wide = static_query(2);
  wide.radius_m = 0.51;
  m = gather(w, wide, none);
  CHECK(m.count() == 4);
  CHECK(m.mean().x() == Approx(5.25));  // (5 + 5 + 5.5 + 5.5) / 4

  // An empty window gathers nothing; the mean falls back to the centre.
  const ScanWindow empty(10, 0.5);
  m = gather(empty, static_query(4), none);
  CHECK(m.count() == 0);
  CHECK(m.mean() == Eigen::Vector3d(5.0, 0.0, 0.0));
}

TEST_CASE("gather centres each older scan where the moving target was at its time") {
  // Target moving at 10 m/s along x: x(t) = 5 + 10 (t - 1.00 s), so 5.0, 5.1, 5.2, 5.3 at the four
  // scans. Each scan has a point on the target; the oldest scan also has a static point at 5.3,
  // where the target is now.
  ScanWindow w(10, 0.5);
  for (int k = 0; k < 4; ++k) {
    const TimeNs t = kT0 + k * kPeriod;
    std::vector<Point> pts = {make_point(5.0F + 0.1F * static_cast<float>(k), 0.0F, 0.0F, t)};
    if (k == 0) pts.push_back(make_point(5.3F, 0.0F, 0.0F, t));
    w.push({t, pts});
  }
  WeightingConfig none;
  none.decay = Decay::none;
  GatherQuery q;
  q.centre = {5.3, 0.0, 0.0};
  q.velocity = {10.0, 0.0, 0.0};
  q.radius_m = 0.05;
  q.scans = 4;
  q.t_scan = kT0 + 3 * kPeriod;

  SECTION("compensated: centres 5.3, 5.2, 5.1, 5.0 find the four target points") {
    q.motion_compensated = true;
    const WeightedMean m = gather(w, q, none);
    CHECK(m.count() == 4);
    CHECK(m.mean().x() == Approx(5.15));  // (5.0 + 5.1 + 5.2 + 5.3) / 4
  }
  SECTION("uncompensated: every scan searched at 5.3 finds the newest point and the static one") {
    q.motion_compensated = false;
    const WeightedMean m = gather(w, q, none);
    CHECK(m.count() == 2);
    CHECK(m.mean().x() == Approx(5.3));
  }
  SECTION("compensation uses the velocity in all three axes") {
    // The same geometry moved onto the z axis: nothing lies along z, so nothing old is found.
    q.motion_compensated = true;
    q.velocity = {0.0, 0.0, 10.0};
    const WeightedMean m = gather(w, q, none);
    CHECK(m.count() == 1);  // only the newest scan, whose centre is not moved
  }
}

TEST_CASE("gather applies the decay weights by point age") {
  const ScanWindow w = static_window();
  SECTION("exponential, gamma = 10/s") {
    WeightingConfig c;
    c.decay = Decay::exponential;
    c.gamma_per_s = 10.0;
    const WeightedMean m = gather(w, static_query(4), c);
    CHECK(m.count() == 4);
    // 1 + e^-0.1 + e^-0.2 + e^-0.3 = 1 + 0.904837 + 0.818731 + 0.740818 = 3.464386
    CHECK(m.weight_sum() == Approx(3.464386391795659));
    // (0.01 e^-0.1 + 0.02 e^-0.2 + 0.03 e^-0.3) / 3.464386 = 0.0137535
    CHECK(m.mean_age_s() == Approx(0.013753528178961043));
  }
  SECTION("linear over the 0.04 s horizon") {
    WeightingConfig c;
    c.decay = Decay::linear;
    const WeightedMean m = gather(w, static_query(4), c);
    CHECK(m.count() == 4);
    CHECK(m.weight_sum() == Approx(2.5));  // 1 + 0.75 + 0.5 + 0.25
  }
  SECTION("linear over a 0.025 s horizon drops the oldest point") {
    WeightingConfig c;
    c.decay = Decay::linear;
    GatherQuery q = static_query(4);
    q.horizon_s = 0.025;
    const WeightedMean m = gather(w, q, c);
    CHECK(m.count() == 3);                 // age 0.03 > horizon: weight 0, not added
    CHECK(m.weight_sum() == Approx(1.8));  // 1 + 0.6 + 0.2
  }
  SECTION("the age is that of the point, not of its scan") {
    ScanWindow one(2, 0.5);
    const TimeNs t = kT0;
    // Two points in one scan, at the scan time and 5 ms before it.
    const std::vector<Point> pts = {make_point(1.0F, 1.0F, 1.0F, t),
                                    make_point(1.0F, 1.0F, 1.02F, t - 5'000'000)};
    one.push({t, pts});
    WeightingConfig c;
    c.gamma_per_s = 10.0;
    GatherQuery q;
    q.centre = {1.0, 1.0, 1.0};
    q.radius_m = 0.1;
    q.scans = 1;
    q.t_scan = t;
    const WeightedMean m = gather(one, q, c);
    CHECK(m.count() == 2);
    CHECK(m.weight_sum() == Approx(1.951229424500714));  // 1 + e^(-10 * 0.005) = 1 + 0.951229
    // (0 * 1 + 0.005 * 0.951229) / 1.951229 = 0.0024375
    CHECK(m.mean_age_s() == Approx(0.005 * 0.951229424500714 / 1.951229424500714));
  }
}
