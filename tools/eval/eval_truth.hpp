#pragma once
// Ground truth in another frame and on another clock than the LiDAR (motion capture in a bag, or
// a TUM file with a world-to-sensor transform): loading it, and after each run the clock offset
// and the rigid world-to-sensor transform, each given or fitted, with the RMSE both ways.

#include <optional>
#include <string>
#include <vector>

#include "uavtrack/core/rigid_fit.hpp"
#include "uavtrack/core/trajectory_error.hpp"

namespace uavtrack::eval {

struct EvalCapture;
struct EvalResults;

// The world-to-sensor transform a capture gives: its truth_transform, or the identity for a TUM
// truth (taken in the sensor frame); nothing for a bag topic without a transform.
std::optional<core::RigidTransform> given_transform(const EvalCapture& c);

// The truth as recorded: TUM (sensor frame unless a transform is given) or a bag topic. A TUM
// truth with a transform or a clock offset is scored like a bag topic's (world_frame).
struct LoadedTruth {
  std::vector<core::TimedPosition> poses;  // on the truth's clock
  bool world_frame = false;  // a bag topic or a TUM file with a transform: not the sensor frame
  std::optional<core::TimeNs> receive_minus_stamp_ns;  // bag truth: for the offset estimate
  std::string error;
};
LoadedTruth load_truth(const EvalCapture& c);

// The clock offset (sensor time - truth time) to start from before the run: given, from the
// bag's receive times of both topics, or from where the two time ranges begin.
struct OffsetGuess {
  core::TimeNs offset_ns = 0;
  std::string source;  // "given", "bag receive times", "first times", "none needed"
};
OffsetGuess guess_offset(const EvalCapture& c, const LoadedTruth& truth,
                         std::optional<core::TimeNs> lidar_receive_minus_sensor_ns,
                         core::TimeNs first_point_ns);

// After a run: what the alignment found and the errors with each transform.
struct TruthAlignment {
  core::TimeNs offset_ns = 0;
  std::string offset_source;             // "given", or "estimated (...)"
  std::optional<core::RigidFit> fitted;  // world to sensor, least squares over the run
  core::TrackError fitted_error;         // RMSE with the fitted transform (hides a constant bias)
  std::optional<core::TrackError> given_error;  // RMSE with the given transform
};

// Aligns the truth (truth clock, world frame) to the run's estimates and scores the run from its
// first estimate on.
TruthAlignment align_truth(const std::vector<core::TimedPosition>& estimates,
                           const std::vector<core::TimedPosition>& truth_world,
                           const EvalCapture& c, const OffsetGuess& guess,
                           const core::ErrorRule& rule);

// A Markdown table of every run scored against world-frame truth: the clock offset, the fitted
// transform, and the RMSE with the fitted and (when given) the given transform, each labelled;
// "" when no run had such truth.
std::string format_alignment(const EvalResults& results);

}  // namespace uavtrack::eval
