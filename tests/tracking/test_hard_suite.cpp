// A short cut of every track of tools/sim/hard.yaml, each around the moment its failure class
// bites, through the default tracker started from the truth: the track must hold (no loss, no
// capture) and stay near the UAV's body centre. The whole suite is evaluated by
// `uavtrack eval` (docs/RESULTS.md); this keeps each class from coming back, in seconds.

#include <catch2/catch.hpp>

#include "simulated_run.hpp"

using namespace uavtrack;
using tracking_test::run_track;

namespace {

struct Cut {
  const char* track;
  double from_s, to_s;
  double max_rmse_m;   // about 1.4 times the worse of what the default tracker gives on seeds 1, 2
  double max_error_m;  // the largest error of one state
};

// The windows: where each track's difficulty is.
const Cut kCuts[] = {
    {"h01-far-approach", 1.0, 5.0, 0.21, 0.60},        // 35 to 27 m: 0.1-0.2 returns per scan
    {"h02-far-approach-dual", 1.0, 5.0, 0.22, 0.56},   // the same, dual return
    {"h03-pass-reverse", 2.0, 5.0, 0.11, 0.25},        // the first stop and reversal at 7 m/s^2
    {"h04-figure-eight-poles", 1.5, 4.5, 0.07, 0.16},  // past the far lobe's pole, 0.3 m away
    {"h05-hover-dash", 2.0, 5.0, 0.11, 0.26},          // hover, then 6 m/s^2 to 9 m/s
    {"h06-low-pass", 0.5, 3.5, 0.09, 0.17},            // 0.5 m above open ground
    {"h07-along-wall", 2.0, 7.5, 0.13, 0.37},          // out along the wall, stop and reversal
    {"h08-spiral", 0.5, 3.5, 0.05, 0.11},              // a tight climbing spiral, 4.5-7.5 m
    {"h09-lossy-ptp", 2.5, 5.5, 0.14, 0.46},           // sharp turns with 5% of datagrams lost
};

}  // namespace

TEST_CASE("every hard-suite track holds through its hard part with the default tracker") {
  horizon::SuiteSpec suite = tracking_test::load_suite(UAVTRACK_HARD_SUITE);
  REQUIRE(suite.tracks.size() == std::size(kCuts));
  suite.seed = GENERATE(1, 2);  // the committed suite's seed and a second one
  for (const Cut& c : kCuts) {
    const auto r = run_track(suite, c.track, c.from_s, c.to_s, core::DualTrackerConfig{});
    INFO("seed " << suite.seed << ", " << c.track << ": rmse " << r.rmse_m << " max "
                 << r.max_error_m << ", " << r.tracking << " of " << r.scans << " scans tracking, "
                 << r.lost << " lost, " << r.captured << " captured; mean radial "
                 << r.mean_los.x());
    CHECK(r.lost == 0);
    CHECK(r.captured == 0);
    CHECK(r.counters.tracks_lost == 0);
    CHECK(r.rmse_m < c.max_rmse_m);
    CHECK(r.max_error_m < c.max_error_m);
  }
}
