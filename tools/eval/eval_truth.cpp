#include "eval_truth.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "eval_capture.hpp"
#include "eval_results.hpp"
#include "tum_reader.hpp"
#include "uavtrack/core/trajectory_alignment.hpp"
#include "uavtrack/recording/bag_poses.hpp"

namespace uavtrack::eval {

std::optional<core::RigidTransform> given_transform(const EvalCapture& c) {
  if (c.truth_transform) return c.truth_transform;
  if (c.truth_topic.empty()) return core::RigidTransform{};
  return std::nullopt;
}

LoadedTruth load_truth(const EvalCapture& c) {
  LoadedTruth t;
  if (!c.truth_topic.empty()) {
    recording::BagPoses p = recording::read_bag_poses(c.pcap, c.truth_topic);
    t.world_frame = true;
    t.receive_minus_stamp_ns = p.receive_minus_stamp_ns;
    for (const auto& pose : p.poses) t.poses.push_back({pose.stamp_ns, pose.position});
    t.error = p.error;
    std::sort(
        t.poses.begin(), t.poses.end(),
        [](const core::TimedPosition& a, const core::TimedPosition& b) { return a.t_ns < b.t_ns; });
    return t;
  }
  pipeline::TumTrajectory tum = pipeline::read_tum(c.truth);
  t.poses = std::move(tum.poses);
  t.error = tum.error;
  t.world_frame = c.truth_transform.has_value() || c.time_offset_ns.has_value();
  return t;
}

OffsetGuess guess_offset(const EvalCapture& c, const LoadedTruth& truth,
                         std::optional<core::TimeNs> lidar_receive_minus_sensor_ns,
                         core::TimeNs first_point_ns) {
  if (c.time_offset_ns) return {*c.time_offset_ns, "given"};
  if (!truth.world_frame) return {0, "none needed"};  // the simulator's truth: sensor clock
  if (truth.receive_minus_stamp_ns && lidar_receive_minus_sensor_ns)
    // Both topics were received on the bag's clock: sensor - truth = (bag - truth) - (bag -
    // sensor).
    return {*truth.receive_minus_stamp_ns - *lidar_receive_minus_sensor_ns, "bag receive times"};
  if (truth.poses.empty()) return {0, "none"};
  const bool overlap =
      first_point_ns >= truth.poses.front().t_ns && first_point_ns <= truth.poses.back().t_ns;
  return {overlap ? 0 : first_point_ns - truth.poses.front().t_ns, "first times"};
}

TruthAlignment align_truth(const std::vector<core::TimedPosition>& estimates,
                           const std::vector<core::TimedPosition>& truth_world,
                           const EvalCapture& c, const OffsetGuess& guess,
                           const core::ErrorRule& rule) {
  TruthAlignment a;
  if (c.time_offset_ns) {
    a.offset_ns = *c.time_offset_ns;
    a.offset_source = "given";
  } else if (guess.source == "bag receive times") {
    // A measurement of the clocks, good to the difference of two delivery delays; the
    // trajectories cannot tell an offset from the tracker's lag (or, on a circle or a line, from
    // a rotation or translation the fit absorbs), so they do not move it.
    a.offset_ns = guess.offset_ns;
    a.offset_source = "estimated from the bag's receive times";
  } else {
    core::OffsetSearch search;
    search.guess_ns = guess.offset_ns;
    search.half_width_ns = 1'000'000'000;
    const auto o = core::estimate_clock_offset(estimates, truth_world, search);
    a.offset_ns = o.value_or(guess.offset_ns);
    a.offset_source = o ? "estimated from the trajectories (" + guess.source +
                              " +- 1 s; absorbs the tracker's lag)"
                        : "guessed (" + guess.source + ")";
  }
  const auto from_first_estimate = [&](std::vector<core::TimedPosition> truth) {
    if (estimates.empty()) return truth;
    const core::TimeNs t0 = estimates.front().t_ns;
    std::erase_if(truth, [t0](const core::TimedPosition& p) { return p.t_ns < t0; });
    return truth;
  };
  a.fitted = core::fit_truth_to_estimates(estimates, truth_world, a.offset_ns);
  if (a.fitted) {
    const auto fitted = core::transform_truth(truth_world, a.offset_ns, a.fitted->transform);
    a.fitted_error = core::evaluate(estimates, from_first_estimate(fitted), rule);
  } else {
    a.fitted_error.incomplete = true;
  }
  if (const auto t = given_transform(c)) {
    const auto given = core::transform_truth(truth_world, a.offset_ns, *t);
    a.given_error = core::evaluate(estimates, from_first_estimate(given), rule);
  }
  return a;
}

namespace {
std::string rmse_cell(const core::TrackError& e) {
  char b[64];
  std::snprintf(b, sizeof b, "%.3f%s", e.rmse_m,
                e.diverged     ? " (diverged)"
                : e.incomplete ? " (incomplete)"
                               : "");
  return b;
}
}  // namespace

std::string format_alignment(const EvalResults& results) {
  std::ostringstream o;
  bool any = false;
  for (const TrackResult& t : results.tracks)
    for (const std::string& m : results.methods) {
      const MethodResult* r = results.find(t, m);
      if (r == nullptr || !r->alignment) continue;
      if (!any) {
        o << "\n## Ground truth in a world frame\n\n"
          << "Clock offset: sensor time - truth time. Fitted: the rigid world-to-sensor transform "
             "(no scale) that best maps the truth onto the run's estimates by least squares "
             "(Umeyama); the RMSE with it hides any constant bias of the estimates. Given: the "
             "transform of --truth-transform (the identity for a TUM truth without one: the sensor "
             "frame). "
             "Both score the run from its first estimate on.\n\n"
          << "| track | method | clock offset (s) | offset from | fitted transform (world to "
             "sensor) | RMSE, fitted transform (m) | RMSE, given transform (m) |\n"
          << "| --- | --- | --- | --- | --- | --- | --- |\n";
        any = true;
      }
      const TruthAlignment& a = *r->alignment;
      char off[32];
      std::snprintf(off, sizeof off, "%.4f", core::to_seconds(a.offset_ns));
      o << "| " << t.name << " | " << m << " | " << off << " | " << a.offset_source << " | "
        << (a.fitted ? core::describe(a.fitted->transform) +
                           (a.fitted->degenerate ? " (degenerate: a straight path)" : "")
                     : std::string("no fit (fewer than 3 estimates on the truth)"))
        << " | " << rmse_cell(a.fitted_error) << " | "
        << (a.given_error ? rmse_cell(*a.given_error) : std::string("-")) << " |\n";
    }
  return o.str();
}

}  // namespace uavtrack::eval
