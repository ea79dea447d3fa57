#pragma once
// What an evaluation produces: per track, per method, the error against ground truth.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval_truth.hpp"
#include "uavtrack/core/trajectory_error.hpp"

namespace uavtrack::eval {

struct MethodResult {
  core::TrackError error;
  std::uint64_t states = 0;  // scans replayed
  // How tracks ended (core::EndReason): no points, settled on the background, diverged.
  struct Ends {
    std::uint64_t no_points = 0, background = 0, diverged = 0;
  } ends;
  // Seconds the track claimed a measurement (status tracking) farther than 0.5 m from the truth:
  // measured on something that is not the UAV.
  double captured_s = 0.0;
  // Runs started by detection: the sensor time of the first start, how many starts, and the
  // known start (where the UAV is first visible) they are measured from.
  std::optional<core::TimeNs> first_start_ns;
  std::uint64_t starts = 0;
  std::optional<core::TimeNs> known_start_ns;
  // The estimates, kept only for the methods that are plotted.
  std::vector<core::TimedPosition> estimates;
  // Truth in a world frame: the clock offset and transforms found (error is then the given
  // transform's, or the fitted one's when none was given).
  std::optional<TruthAlignment> alignment;
  // RMSE, or nothing when the rule calls the run N/A.
  std::optional<double> rmse() const {
    if (error.not_available()) return std::nullopt;
    return error.rmse_m;
  }
};

struct TrackResult {
  std::string name;
  double duration_s = 0.0;       // span of the ground truth
  double turn_rate_radps = 0.0;  // mean heading rate of the truth while moving (see known_start)
  std::map<std::string, MethodResult> methods;  // by method name
  std::vector<core::TimedPosition> truth;       // kept for the plots
};

struct EvalResults {
  core::ErrorRule rule;
  std::vector<std::string> methods;  // in catalogue order
  std::vector<TrackResult> tracks;   // sorted by name
  const MethodResult* find(const TrackResult& t, const std::string& method) const {
    const auto it = t.methods.find(method);
    return it == t.methods.end() ? nullptr : &it->second;
  }
};

}  // namespace uavtrack::eval
