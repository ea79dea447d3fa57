// Each robustness mechanism of the tracker, on Horizon data from the simulator (tools/horizon),
// with the mechanism and without it, on whole tracks of the hard suite and both its seeds: the
// static scene when the UAV leaves over the ground, the UAV-sized group far away, the
// expected-point lifecycle along a wall, the body-centre correction at several ranges, and the IMM
// through reversals.

#include <catch2/catch.hpp>

#include "../horizon/sim_suite_text.hpp"
#include "simulated_run.hpp"

using namespace uavtrack;
using tracking_test::run_track;

namespace {

core::DualTrackerConfig without_scene(core::DualTrackerConfig c = {}) {
  c.association = core::Association::sphere_mean;
  c.static_mask = false;
  c.background_end_s = 0.0;
  return c;
}

const horizon::SuiteSpec& hard(std::uint64_t seed) {
  static horizon::SuiteSpec suites[2] = {tracking_test::load_suite(UAVTRACK_HARD_SUITE),
                                         tracking_test::load_suite(UAVTRACK_HARD_SUITE)};
  suites[1].seed = 2;
  return suites[seed == 1 ? 0 : 1];
}

std::string hover_suite() {
  std::string y = suite_head_yaml("hovers", "0") + R"(scenes:
  field: {kind: field, ground_z_m: -1.5, reflectivity: {floor: 25}, poles: [], boxes: [],
          people: [], movers: []}
tracks:
)";
  for (const int range : {5, 10, 20}) {
    y += "  - name: hover-" + std::to_string(range) + R"(
    description: a hover
    scene: field
    duration_s: 3
)" + kQuadrotorYaml +
         R"(      trajectory:
        start: [)" +
         std::to_string(range) +
         R"(, 1.0, 0.3]
        heading_deg: 30
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: hover, duration_s: 3}
)";
  }
  return y;
}

}  // namespace

TEST_CASE(
    "low over the ground the track ends when the UAV leaves instead of sitting on the ground") {
  // The low pass, 0.5 m above the ground, leaves the field of view at about 10.6 s: without
  // the scene's mask and the UAV's group the sphere takes in the ground and the estimate stays.
  for (const std::uint64_t seed : {1, 2}) {
    const auto r = run_track(hard(seed), "h06-low-pass", 0.5, 12.0, {});
    const auto bare = run_track(hard(seed), "h06-low-pass", 0.5, 12.0, without_scene());
    INFO("seed " << seed << ": rmse " << r.rmse_m << " max " << r.max_error_m << ", " << r.captured
                 << " captured, " << r.counters.tracks_lost << " ended; without the scene: rmse "
                 << bare.rmse_m << ", " << bare.captured << " captured, "
                 << bare.counters.tracks_lost << " ended");
    CHECK(r.captured == 0);
    CHECK(r.counters.tracks_lost == 1);
    CHECK(r.lost > 0);
    CHECK(bare.captured > 50);
    CHECK(bare.counters.tracks_lost == 0);
  }
}

TEST_CASE("far and sparse, the UAV's group is closer to the body than the sphere's mean") {
  // The far approach, 35 to 4 m, 0.1 to 0.2 returns per scan for its first seconds.
  core::DualTrackerConfig sphere;
  sphere.association = core::Association::sphere_mean;
  for (const std::uint64_t seed : {1, 2}) {
    const auto r = run_track(hard(seed), "h01-far-approach", 0.5, 13.3, {});
    const auto mean = run_track(hard(seed), "h01-far-approach", 0.5, 13.3, sphere);
    INFO("seed " << seed << ": rmse " << r.rmse_m << ", the sphere's mean " << mean.rmse_m);
    CHECK(r.lost == 0);
    CHECK(r.counters.tracks_lost == 0);
    CHECK(r.rmse_m < 0.15);
    CHECK(mean.rmse_m > 1.05 * r.rmse_m);
  }
}

TEST_CASE("the time to loss from the expected returns holds the track the fixed second loses") {
  // Out along a wall and back: the paper's fixed rule (1 s, windows from the speed term alone)
  // ends the track on one of the two seeds, the expected-point lifecycle on neither.
  core::DualTrackerConfig paper_lifecycle;
  paper_lifecycle.lifecycle = core::Lifecycle::fixed;
  paper_lifecycle.window_policy.hold_min_points = false;
  std::uint64_t fixed_ends = 0;
  for (const std::uint64_t seed : {1, 2}) {
    const auto r = run_track(hard(seed), "h07-along-wall", 0.5, 11.9, {});
    const auto fixed = run_track(hard(seed), "h07-along-wall", 0.5, 11.9, paper_lifecycle);
    INFO("seed " << seed << ": " << r.lost << " scans lost; with the fixed rule " << fixed.lost
                 << " scans lost, " << fixed.counters.tracks_lost << " tracks ended");
    CHECK(r.lost == 0);
    CHECK(r.counters.tracks_lost == 0);
    fixed_ends += fixed.counters.tracks_lost;
  }
  CHECK(fixed_ends > 0);
}

TEST_CASE("the body-centre correction takes out the near-side bias at 5, 10 and 20 m") {
  horizon::SuiteLoad load = horizon::load_suite_text(hover_suite(), "hovers");
  REQUIRE(load.suite);
  core::DualTrackerConfig raw;
  raw.body_offset_m = 0.0;
  for (const int range : {5, 10, 20}) {
    const std::string name = "hover-" + std::to_string(range);
    const auto corrected = run_track(*load.suite, name, 0.1, 3.0, {}, 0.5);
    const auto uncorrected = run_track(*load.suite, name, 0.1, 3.0, raw, 0.5);
    INFO(name << ": mean radial error " << corrected.mean_los.x() << " m, without correction "
              << uncorrected.mean_los.x() << " m");
    CHECK(uncorrected.mean_los.x() < -0.025);  // the near side is seen
    CHECK(std::abs(corrected.mean_los.x()) < 0.015);
  }
}

TEST_CASE("through a stop and reversal at 7 m/s^2 the IMM holds the track") {
  // Seed 1's pass: 6 m/s at 13 m, braking at 7 m/s^2 from 2.8 s, back to 6 m/s by 4.6 s; and
  // the stop and turn back 0.5 m from a wall.
  for (const std::uint64_t seed : {1, 2}) {
    const auto r = run_track(hard(seed), "h03-pass-reverse", 2.0, 5.0, {});
    INFO("seed " << seed << ": pass rmse " << r.rmse_m << " max " << r.max_error_m);
    CHECK(r.lost == 0);
    CHECK(r.max_error_m < 0.25);
    core::DualTrackerConfig ctrv;
    ctrv.model = core::MotionModel::ekf_ctrv;
    const auto wall = run_track(hard(seed), "h07-along-wall", 2.0, 7.5, {});
    const auto wall_ctrv = run_track(hard(seed), "h07-along-wall", 2.0, 7.5, ctrv);
    INFO("wall: IMM rmse " << wall.rmse_m << " max " << wall.max_error_m << "; EKF-CTRV "
                           << wall_ctrv.rmse_m << " max " << wall_ctrv.max_error_m);
    CHECK(wall.lost == 0);
    CHECK(wall.max_error_m < 0.4);
    CHECK(wall_ctrv.max_error_m > 1.0);  // its heading is lost at the stop
  }
}
