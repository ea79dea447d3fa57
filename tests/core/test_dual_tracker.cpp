#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "synthetic_stream.hpp"
#include "uavtrack/core/dual_tracker.hpp"

using namespace uavtrack;
using core::DualTracker;
using core::DualTrackerConfig;
using core::MotionModel;
using core::TrackStatus;

namespace {

struct RunResult {
  double rmse_m = 0.0;
  int states = 0;
  int scans = 0;
  int lost_scans = 0;
  int coasting_scans = 0;
  double max_error_m = 0.0;
  double max_error_after_gap_m = 0.0;  // from 0.3 s after the last hidden interval
};

// Runs a tracker started at the true position over `seconds` of the stream; the first
// `settle_s` seconds are left out of the error (the filter converging from zero velocity).
RunResult run(DualTracker& tracker, synthetic::SyntheticStream& stream, double seconds,
              double settle_s = 0.3, double gap_end_s = -1.0) {
  RunResult r;
  tracker.start(stream.truth_at(0.0));
  double sum2 = 0.0;
  int n = 0;
  const int scans = static_cast<int>(std::lround(seconds / 0.01));
  for (int i = 0; i < scans; ++i) {
    const auto points = stream.next_scan();
    const core::TrackState s = tracker.step({stream.scan_time_ns(), points});
    ++r.scans;
    if (s.status == TrackStatus::lost) ++r.lost_scans;
    if (s.status == TrackStatus::coasting) ++r.coasting_scans;
    if (!s.has_estimate) continue;
    ++r.states;
    const double t = stream.scan_time_s();
    const double e = (s.position - stream.truth_at(t)).norm();
    if (t < settle_s) continue;
    sum2 += e * e;
    ++n;
    r.max_error_m = std::max(r.max_error_m, e);
    if (gap_end_s >= 0.0 && t > gap_end_s + 0.3)
      r.max_error_after_gap_m = std::max(r.max_error_after_gap_m, e);
  }
  r.rmse_m = n > 0 ? std::sqrt(sum2 / n) : std::numeric_limits<double>::infinity();
  return r;
}

synthetic::StreamConfig scene(std::uint64_t seed) {
  synthetic::StreamConfig c;
  c.seed = seed;
  return c;
}

}  // namespace

TEST_CASE("dual EKF and IMM keep a 5 m/s circle with clutter near the path within 5 cm RMSE") {
  auto config = scene(11);
  // Clutter blobs 0.7 m outside the circle, where a loose search would pick them up.
  for (double a = 0.0; a < 6.28; a += 0.8)
    config.clutter.emplace_back(9.0 + 5.7 * std::cos(a), 5.7 * std::sin(a), 1.5);
  synthetic::SyntheticStream stream(config, synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0));
  DualTrackerConfig c;
  c.model = GENERATE(MotionModel::ekf_ctrv, MotionModel::imm);
  DualTracker tracker(synthetic::tracker_config_for(config, c));
  const RunResult r = run(tracker, stream, 8.0);
  INFO("rmse " << r.rmse_m << " max " << r.max_error_m);
  CHECK(r.lost_scans == 0);
  CHECK(r.states == r.scans);
  CHECK(r.rmse_m < 0.05);
}

TEST_CASE("dual KF keeps a 5 m/s circle within 5 cm RMSE") {
  synthetic::SyntheticStream stream(scene(12), synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0));
  DualTrackerConfig c;
  c.model = MotionModel::kf_cv;
  DualTracker tracker(synthetic::tracker_config_for(scene(12), c));
  const RunResult r = run(tracker, stream, 8.0);
  INFO("rmse " << r.rmse_m << " max " << r.max_error_m);
  CHECK(r.lost_scans == 0);
  CHECK(r.rmse_m < 0.05);
}

TEST_CASE("dual trackers keep a straight 8 m/s pass with clutter within 5 cm RMSE") {
  auto config = scene(13);
  for (double y = -8.0; y <= 8.0; y += 2.0) config.clutter.emplace_back(8.8, y, 2.0);
  const auto model = GENERATE(MotionModel::kf_cv, MotionModel::ekf_ctrv, MotionModel::imm);
  synthetic::SyntheticStream stream(config,
                                    synthetic::straight({8.0, -10.0, 2.0}, {0.0, 8.0, 0.0}));
  DualTrackerConfig c;
  c.model = model;
  DualTracker tracker(synthetic::tracker_config_for(config, c));
  // Started with the pass's speed, as an operator's command or the detector would give it.
  tracker.start(stream.truth_at(0.0), {0.0, 8.0, 0.0});
  const RunResult r = run(tracker, stream, 2.5, 0.1);
  INFO("model " << static_cast<int>(model) << " rmse " << r.rmse_m << " max " << r.max_error_m);
  CHECK(r.lost_scans == 0);
  CHECK(r.rmse_m < 0.05);
}

TEST_CASE("with 0.5 s of missing points the tracker coasts and recovers") {
  auto config = scene(14);
  config.hidden = {{3.0, 3.5}};
  const auto model = GENERATE(MotionModel::kf_cv, MotionModel::ekf_ctrv, MotionModel::imm);
  synthetic::SyntheticStream stream(config, synthetic::circle({12.0, 0.0, 2.0}, 10.0, 5.0));
  DualTrackerConfig c;
  c.model = model;
  c.lifecycle = core::Lifecycle::fixed;
  DualTracker tracker(synthetic::tracker_config_for(config, c));
  const RunResult r = run(tracker, stream, 6.0, 0.3, 3.5);
  INFO("model " << static_cast<int>(model) << " rmse " << r.rmse_m << " after gap max "
                << r.max_error_after_gap_m);
  CHECK(r.lost_scans == 0);
  CHECK(r.coasting_scans >= 40);  // the gap, less the scans the dense window still bridges
  CHECK(r.max_error_after_gap_m < 0.15);
}

TEST_CASE("no points for longer than lost_after_s: the track is lost, then restarts") {
  auto config = scene(15);
  config.hidden = {{1.0, 10.0}};
  synthetic::SyntheticStream stream(config, synthetic::straight({10.0, 0.0, 2.0}, {0.0, 1.0, 0.0}));
  DualTrackerConfig c;
  c.lost_after_s = 0.5;
  c.lifecycle = core::Lifecycle::fixed;
  DualTracker tracker(synthetic::tracker_config_for(config, c));
  const RunResult r = run(tracker, stream, 2.0);
  // Lost after 1.0 s + 0.5 s of coasting + the dense window's last points.
  CHECK(r.lost_scans > 30);
  CHECK(r.lost_scans < 50);
  CHECK(tracker.counters().tracks_lost == 1);
  CHECK(tracker.counters().lost_no_points == 1);
  const auto points = stream.next_scan();
  CHECK(tracker.step({stream.scan_time_ns(), points}).status == TrackStatus::lost);
  REQUIRE(tracker.start(stream.truth_at(2.0)));
  CHECK(tracker.step({stream.scan_time_ns() + 1, {}}).status == TrackStatus::coasting);
}

TEST_CASE("the constant-window baselines track a slow pass") {
  const int scans = GENERATE(2, 5, 10, 20, 50);
  synthetic::SyntheticStream stream(scene(16),
                                    synthetic::straight({10.0, -2.0, 2.0}, {0.0, 1.0, 0.0}));
  DualTracker tracker(synthetic::tracker_config_for(scene(16), core::baseline_config(scans)));
  const RunResult r = run(tracker, stream, 3.0, 0.6);
  INFO("window " << scans << " rmse " << r.rmse_m);
  CHECK(r.lost_scans == 0);
  CHECK(r.rmse_m < 0.05);
}

TEST_CASE("bad input: invalid points are counted, empty and old scans handled, nothing throws") {
  auto config = scene(17);
  config.invalid_fraction = 0.2;
  synthetic::SyntheticStream stream(config, synthetic::straight({10.0, 0.0, 2.0}, {0.0, 1.0, 0.0}));
  DualTracker tracker(synthetic::tracker_config_for(config));
  tracker.start(stream.truth_at(0.0));
  core::TimeNs last = 0;
  for (int i = 0; i < 50; ++i) {
    const auto points = stream.next_scan();
    last = stream.scan_time_ns();
    CHECK(tracker.step({last, points}).status == TrackStatus::tracking);
  }
  const auto counters = tracker.counters();
  CHECK(counters.points.non_finite > 0);
  CHECK(counters.points.no_return > 0);
  // 20% of 2,400 background points per scan over 50 scans are invalid: about 24,000.
  const auto invalid = counters.points.non_finite + counters.points.no_return;
  CHECK(invalid > 22000u);
  CHECK(invalid < 26000u);

  // An old scan is rejected and changes nothing.
  const core::TrackState old = tracker.step({last - 5'000'000, {}});
  CHECK(old.scan_rejected);
  CHECK(tracker.counters().scans_rejected == 1);
  CHECK(tracker.counters().scans == 50);
  // An empty scan is a scan without a measurement.
  const core::TrackState empty = tracker.step({last + 10'000'000, {}});
  CHECK_FALSE(empty.scan_rejected);
  CHECK(empty.scan_index == 51);
  CHECK(empty.has_estimate);
  CHECK(empty.status == TrackStatus::tracking);  // older scans of the windows still hold points
  // Points at huge or NaN coordinates only, and a NaN start, are survived.
  std::vector<core::Point> wild(100, core::Point{1e30F, -1e30F, 1e30F, 0, 0, last});
  CHECK_NOTHROW(tracker.step({last + 20'000'000, wild}));
  CHECK_FALSE(tracker.start({std::nan(""), 0.0, 0.0}));
}

TEST_CASE("configuration out of range is rejected with the parameter's name and range") {
  DualTrackerConfig c;
  c.ast.max_scans = 80;
  c.gate_probability = 2.0;
  try {
    DualTracker t(c);
    FAIL("accepted a bad configuration");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("ast.max_scans = 80") && Catch::Contains("[1, 50]"));
    CHECK_THAT(what, Catch::Contains("gate_probability = 2"));
  }
}

TEST_CASE("windows adapt: AST shortens for a fast UAV, ADT lengthens with distance") {
  auto config = scene(18);
  synthetic::SyntheticStream fast(config, synthetic::straight({6.0, -10.0, 2.0}, {0.0, 8.0, 0.0}));
  DualTracker tracker(synthetic::tracker_config_for(config));
  tracker.start(fast.truth_at(0.0), {0.0, 8.0, 0.0});
  core::TrackState s;
  for (int i = 0; i < 100; ++i) {
    const auto pts = fast.next_scan();
    s = tracker.step({fast.scan_time_ns(), pts});
  }
  CHECK(s.ast.window_scans <= 3);  // 0.5 * 0.4 m / (8 m/s * 10 ms) = 2.5 scans
  CHECK(s.adt.window_scans == 10);
  synthetic::SyntheticStream far(config, synthetic::straight({30.0, 0.0, 2.0}, {0.0, 0.2, 0.0}));
  DualTracker far_tracker(synthetic::tracker_config_for(config));
  far_tracker.start(far.truth_at(0.0));
  for (int i = 0; i < 100; ++i) {
    const auto pts = far.next_scan();
    s = far_tracker.step({far.scan_time_ns(), pts});
  }
  // Eq. 4 at 30 m with d_max = 4 sqrt(50 * 40 / 4) = 89 m: 10 + 40 * 30 / 89 = 23.5 scans.
  CHECK(s.adt.window_scans >= 22);
  CHECK(s.adt.window_scans <= 25);
  CHECK(s.ast.window_scans == 5);  // d_max of AST is 28 m: the longest window
}

TEST_CASE("a restarted sensor clock empties the window and the track goes on") {
  synthetic::SyntheticStream before(scene(19),
                                    synthetic::straight({10.0, 0.0, 2.0}, {0.0, 1.0, 0.0}));
  DualTracker tracker(synthetic::tracker_config_for(scene(19)));
  tracker.start(before.truth_at(0.0));
  core::TrackState s;
  for (int i = 0; i < 100; ++i) {
    const auto pts = before.next_scan();
    s = tracker.step({before.scan_time_ns(), pts});
  }
  REQUIRE(s.status == TrackStatus::tracking);
  const Eigen::Vector3d where = s.position;
  // The device rebooted: its clock starts again near 0 while the UAV stays where it was.
  auto config = scene(20);
  config.t0_ns = 10'000'000;
  synthetic::SyntheticStream after(config, [&](double) { return where; });
  for (int i = 0; i < 50; ++i) {
    const auto pts = after.next_scan();
    s = tracker.step({after.scan_time_ns(), pts});
    CHECK_FALSE(s.scan_rejected);
  }
  CHECK(tracker.counters().clock_resets == 1);
  CHECK(s.status == TrackStatus::tracking);
  CHECK((s.position - where).norm() < 0.1);
  // A scan a little older than the last one is still rejected.
  CHECK(tracker.step({after.scan_time_ns() - 5'000'000, {}}).scan_rejected);
}

TEST_CASE("EKF and IMM started in a hover keep a fast straight pass that follows it straight") {
  // 0.5 s at rest, then 4.5 m/s^2 along +y to 9 m/s: the heading is unknown until the UAV moves,
  // so CTRV must not take over from a heading guessed out of the noise of a hover.
  auto config = scene(21);
  config.points_at_4m = 10.0;  // about 1 point per scan at 12 m: a sparse, noisy hover
  const Eigen::Vector3d start{12.0, -6.0, 1.0};
  const synthetic::Trajectory pass = [start](double t) {
    const double m = std::clamp(t - 0.5, 0.0, 2.0);
    const double y = 0.5 * 4.5 * m * m + 9.0 * std::max(0.0, t - 2.5);
    return Eigen::Vector3d(start.x(), start.y() + y, start.z());
  };
  synthetic::SyntheticStream stream(config, pass);
  DualTrackerConfig c;
  c.model = GENERATE(MotionModel::ekf_ctrv, MotionModel::imm);
  DualTracker tracker(synthetic::tracker_config_for(config, c));
  const RunResult r = run(tracker, stream, 3.0);
  INFO("rmse " << r.rmse_m << " max " << r.max_error_m);
  CHECK(r.lost_scans == 0);
  CHECK(r.max_error_m < 0.5);
  CHECK(r.rmse_m < 0.15);
}

TEST_CASE("scene learning held and released leaves the tracker as if never held") {
  const auto config = scene(31);
  synthetic::SyntheticStream a_stream(config, synthetic::circle({12.0, 0.0, 2.0}, 5.0, 5.0));
  synthetic::SyntheticStream b_stream(config, synthetic::circle({12.0, 0.0, 2.0}, 5.0, 5.0));
  DualTracker a(synthetic::tracker_config_for(config));
  DualTracker b(synthetic::tracker_config_for(config));
  for (int i = 0; i < 200; ++i) {
    if (i == 60) {
      b.hold_scene_learning();
      CHECK(b.scene().voxels() == a.scene().voxels());
    }
    // A start releases the hold first (as a scan with a track would).
    if (i == 64) {
      CHECK(b.scene().voxels() < a.scene().voxels());  // the held scans are not learnt yet
      REQUIRE(a.start(a_stream.truth_at(a_stream.scan_time_s() + 0.01)));
      REQUIRE(b.start(b_stream.truth_at(b_stream.scan_time_s() + 0.01)));
      CHECK(b.scene().voxels() == a.scene().voxels());
    }
    if (i == 150) b.hold_scene_learning();  // a scan with a track releases it at once
    const auto pa = a_stream.next_scan();
    const auto pb = b_stream.next_scan();
    const core::TrackState sa = a.step({a_stream.scan_time_ns(), pa});
    const core::TrackState sb = b.step({b_stream.scan_time_ns(), pb});
    REQUIRE(sa.status == sb.status);
    REQUIRE(sa.position == sb.position);
    REQUIRE(sa.covariance == sb.covariance);
  }
  CHECK(a.scene().voxels() == b.scene().voxels());
  CHECK(a.counters().tracks_started == 1);
}
