#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "uavtrack/core/window_policy.hpp"

using namespace uavtrack::core;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool names(const ConfigErrors& e, const std::string& parameter) {
  for (const ConfigError& err : e)
    if (err.parameter == parameter) return true;
  return false;
}

// The parameters the hand-computed cases below use (N4 = 40, the speed term alone).
WindowPolicyConfig policy() {
  WindowPolicyConfig c;
  c.points_at_4m = 40.0;
  c.hold_min_points = false;
  return c;
}

}  // namespace

TEST_CASE("points_at_distance is 16 N4 / d^2 (Eq. 5)") {
  CHECK(points_at_distance(40.0, 4.0) == Approx(40.0));   // 16 * 40 / 16
  CHECK(points_at_distance(40.0, 8.0) == Approx(10.0));   // 16 * 40 / 64
  CHECK(points_at_distance(40.0, 2.0) == Approx(160.0));  // 16 * 40 / 4
  CHECK(points_at_distance(100.0, 20.0) == Approx(4.0));  // 16 * 100 / 400
}

TEST_CASE("max_distance is 4 sqrt(I_max N4 / N_min) (Eq. 6)") {
  const WindowPolicyConfig c = policy();                          // N4 = 40, N_min = 4
  CHECK(max_distance(c, {1, 5}) == Approx(28.284271247461902));   // 4 sqrt(5 * 40 / 4) = 4 sqrt 50
  CHECK(max_distance(c, {10, 50}) == Approx(89.44271909999159));  // 4 sqrt(500)
  WindowPolicyConfig d;
  d.points_at_4m = 100.0;
  d.min_points = 25.0;
  const WindowRange r{1, 4};
  CHECK(max_distance(d, r) == Approx(16.0));  // 4 sqrt(4 * 100 / 25) = 4 * 4
  // At d_max the longest window holds exactly N_min points: 4 * 16 * 100 / 256 = 25.
  CHECK(r.max_scans * points_at_distance(d.points_at_4m, max_distance(d, r)) ==
        Approx(d.min_points));
}

TEST_CASE("distance_window is linear from I_min at 0 to I_max at d_max (Eq. 4)") {
  const WindowRange r{10, 50};
  const double d_max = 89.44271909999159;
  CHECK(distance_window(r, 0.0, d_max) == Approx(10.0));
  CHECK(distance_window(r, d_max / 2.0, d_max) == Approx(30.0));  // 10 + 40 / 2
  CHECK(distance_window(r, d_max, d_max) == Approx(50.0));
  CHECK(distance_window(r, 2.0 * d_max, d_max) == Approx(90.0));  // unclamped: 10 + 40 * 2
  CHECK(distance_window({1, 5}, 7.0, 28.0) == Approx(2.0));       // 1 + 4 * 7 / 28
}

TEST_CASE("speed_window bounds the motion blur") {
  const WindowPolicyConfig c = policy();  // blur 0.5 of 0.4 m over scans of 10 ms
  // I = 0.5 * 0.4 / (v * 0.01) = 20 / v
  CHECK(speed_window(c, 2.0) == Approx(10.0));
  CHECK(speed_window(c, 1.0) == Approx(20.0));
  CHECK(speed_window(c, 40.0) == Approx(0.5));
  // The blur over the bound window is exactly the allowed fraction: v I T = 0.2 m.
  CHECK(3.0 * speed_window(c, 3.0) * c.scan_period_s == Approx(0.2));
  CHECK(std::isinf(speed_window(c, 0.0)));
  CHECK(std::isinf(speed_window(c, -1.0)));
  CHECK(std::isinf(speed_window(c, kNaN)));
}

TEST_CASE("window_length clamps, rounds and takes the smaller term") {
  const WindowPolicyConfig c = policy();
  const WindowRange r{10, 50};
  const double d_max = max_distance(c, r);  // 89.4427
  SECTION("distance only (standing target)") {
    CHECK(window_length(c, r, 0.0, 0.0) == 10);
    CHECK(window_length(c, r, d_max / 2.0, 0.0) == 30);
    CHECK(window_length(c, r, d_max, 0.0) == 50);
    CHECK(window_length(c, r, 200.0, 0.0) == 50);         // beyond d_max: clamped to I_max
    CHECK(window_length(c, r, -d_max / 2.0, 0.0) == 30);  // the distance is a magnitude
  }
  SECTION("rounding to the nearest scan") {
    CHECK(window_length(c, r, 0.06 * d_max, 0.0) == 12);   // 10 + 40 * 0.06 = 12.4
    CHECK(window_length(c, r, 0.065 * d_max, 0.0) == 13);  // 10 + 40 * 0.065 = 12.6
    CHECK(window_length(c, {1, 5}, 10.0, 0.0) == 2);       // 1 + 4 * 10 / 28.28 = 2.41
  }
  SECTION("the speed term bounds the window") {
    CHECK(window_length(c, r, d_max / 2.0, 1.0) == 20);    // min(30, 20 / 1)
    CHECK(window_length(c, r, d_max / 2.0, 1.5) == 13);    // min(30, floor(13.33))
    CHECK(window_length(c, r, d_max / 2.0, 0.5) == 30);    // min(30, 40)
    CHECK(window_length(c, r, d_max / 2.0, 100.0) == 10);  // floor(0.2) = 0, raised to I_min
    CHECK(window_length(c, r, d_max, 1.0) == 20);          // min(50, 20)
  }
  SECTION("hold_min_points: the speed term keeps the scans that hold N_min expected points") {
    WindowPolicyConfig h = c;
    h.hold_min_points = true;
    // At d_max / 2 = 44.7 m, Eq. 5 gives 16 * 40 / 2000 = 0.32 points per scan: 13 scans hold 4.
    CHECK(scans_for_min_points(h, d_max / 2.0) == Approx(13.0));
    CHECK(window_length(h, r, d_max / 2.0, 100.0) == 13);  // speed bound 0, raised to 13
    CHECK(window_length(h, r, d_max / 2.0, 1.0) == 20);    // the speed bound 20 holds enough
    CHECK(window_length(h, r, d_max, 1.0) == 50);          // 0.08 points per scan: all 50, not 20
    // Near, one scan holds 4 points: the usual min(Eq. 4 = 11.8, 13.3) stands.
    CHECK(scans_for_min_points(h, 4.0) == Approx(1.0));
    CHECK(window_length(h, r, 4.0, 1.5) == 12);
    // Up to d_max the scans needed, I_max (d / d_max)^2, stay below Eq. 4's linear I(d).
    for (double f = 0.1; f <= 1.0; f += 0.1)
      CHECK(scans_for_min_points(h, f * d_max) <= distance_window(r, f * d_max, d_max) + 1.0);
    // Standing still, the speed term is not involved.
    CHECK(window_length(h, r, d_max / 2.0, 0.0) == 30);
  }
  SECTION("speed_term = false is the paper's distance-only window") {
    WindowPolicyConfig d = c;
    d.speed_term = false;
    CHECK(window_length(d, r, d_max / 2.0, 1.0) == 30);
    CHECK(window_length(d, r, d_max / 2.0, 100.0) == 30);
    CHECK(window_length(d, r, d_max, 50.0) == 50);
  }
  SECTION("non-finite distance and speed") {
    CHECK(window_length(c, r, kNaN, 0.0) == 10);  // an unknown distance counts as 0
    CHECK(window_length(c, r, kInf, 0.0) == 10);
    CHECK(window_length(c, r, -kInf, 0.0) == 10);
    CHECK(window_length(c, r, d_max / 2.0, kNaN) == 30);  // an unknown speed is ignored
    CHECK(window_length(c, r, d_max / 2.0, kInf) == 30);
    CHECK(window_length(c, r, d_max / 2.0, -kInf) == 30);
    CHECK(window_length(c, r, kNaN, kNaN) == 10);
    const int n = window_length(c, r, 1e308, 1e-308);
    CHECK(n >= r.min_scans);
    CHECK(n <= r.max_scans);
  }
  SECTION("a single-length range always yields that length") {
    const WindowRange one{7, 7};
    for (const double d : {0.0, 5.0, 500.0, kNaN})
      for (const double v : {0.0, 1.0, 1000.0, kInf}) CHECK(window_length(c, one, d, v) == 7);
  }
}

TEST_CASE("validate(WindowRange) names the parameter") {
  CHECK(validate(WindowRange{1, 5}, "ast", 50).empty());
  CHECK(validate(WindowRange{50, 50}, "adt", 50).empty());
  ConfigErrors e = validate(WindowRange{0, 5}, "ast", 50);
  REQUIRE(e.size() == 1);
  CHECK(e[0].parameter == "ast.min_scans");
  CHECK(e[0].allowed == "[1, 50] (integer)");
  CHECK(e[0].value == "0");
  e = validate(WindowRange{10, 5}, "adt", 50);  // max below min
  REQUIRE(e.size() == 1);
  CHECK(e[0].parameter == "adt.max_scans");
  CHECK(e[0].allowed == "[10, 50] (integer)");
  e = validate(WindowRange{1, 60}, "ast", 50);  // beyond the window capacity
  REQUIRE(e.size() == 1);
  CHECK(e[0].parameter == "ast.max_scans");
  e = validate(WindowRange{60, 70}, "adt", 50);
  CHECK(e.size() == 2);
  CHECK(names(e, "adt.min_scans"));
  CHECK(names(e, "adt.max_scans"));
}

TEST_CASE("validate(WindowPolicyConfig) names the parameter") {
  CHECK(validate(WindowPolicyConfig{}).empty());
  WindowPolicyConfig c;
  c.points_at_4m = 0.0;
  c.min_points = 0.5;
  c.uav_size_m = 10.0;
  c.max_blur_fraction = 0.0;
  c.scan_period_s = kNaN;
  const ConfigErrors e = validate(c);
  CHECK(e.size() == 5);
  CHECK(names(e, "window_policy.points_at_4m"));
  CHECK(names(e, "window_policy.min_points"));
  CHECK(names(e, "window_policy.uav_size_m"));
  CHECK(names(e, "window_policy.max_blur_fraction"));
  CHECK(names(e, "window_policy.scan_period_s"));
  WindowPolicyConfig d;
  d.scan_period_s = 2.0;
  const ConfigErrors f = validate(d, "policy");
  REQUIRE(f.size() == 1);
  CHECK(f[0].parameter == "policy.scan_period_s");
  CHECK(f[0].message().find("policy.scan_period_s = 2") == 0);
}
