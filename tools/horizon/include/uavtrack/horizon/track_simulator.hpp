#pragma once
// One track of the simulator (pure: no I/O): the scan pattern fired record by record into the
// scene, each record at its own time, and the facts about the UAV's visibility that others need
// (when it is first seen, when it is hidden or blocked from view).

#include <cstdint>
#include <optional>
#include <vector>

#include "uavtrack/core/point.hpp"
#include "uavtrack/horizon/rng.hpp"
#include "uavtrack/horizon/scan_pattern.hpp"
#include "uavtrack/horizon/scene.hpp"
#include "uavtrack/horizon/sensor_model.hpp"

namespace uavtrack::horizon {

struct SensorConfig {
  ScanPatternConfig pattern;
  SensorNoiseConfig noise;
  std::int64_t record_interval_ns = 4'167;  // the data type's (Horizon: 240,000 records/s)
  core::TimeNs t0_ns = 1'000'000'000;       // sensor time of the track's t = 0
  int returns = 1;                          // per firing: 2 for the dual-return data types
};

class TrackSimulator {
 public:
  TrackSimulator(const SensorConfig& sensor, const Scene& scene, std::uint64_t seed);
  // Record k of the track, fired at t0 + k * interval on line k mod lines. Records must be asked
  // for in order (0, 1, 2, ...) for the noise to be reproducible.
  Firing fire(std::int64_t k);
  core::TimeNs record_time_ns(std::int64_t k) const;
  double record_time_s(std::int64_t k) const;
  const Scene& scene() const { return scene_; }
  const SensorConfig& sensor() const { return sensor_; }

 private:
  SensorConfig sensor_;
  const Scene& scene_;
  ScanPattern pattern_;
  Rng rng_;
};

// Visibility facts gathered per 10 ms scan as records are fired. A single scan holds few points
// on a distant UAV (about one at 10 m), so the facts are judged over windows of 10 scans (0.1 s).
struct VisibilityFacts {
  // End of the first 0.1 s window with >= kMinPoints returns on the UAV while it is within
  // kMaxRangeM; nullopt if never.
  std::optional<double> first_visible_s;
  // Where, over a 0.1 s window, at least as many beams towards the UAV were blocked by something
  // nearer as reached it (gaps shorter than the window merged).
  std::vector<Interval> occluded;
  std::uint64_t uav_points = 0;
  std::uint64_t scans_with_uav_points = 0;
  int max_uav_points_per_scan = 0;
  std::uint64_t returns = 0, firings = 0;
  std::vector<int> uav_points_per_scan;
};

class VisibilityCounter {
 public:
  static constexpr double kScanS = 0.01;
  static constexpr int kWindowScans = 10;
  static constexpr int kMinPoints = 3;        // "a few returns"
  static constexpr double kMaxRangeM = 40.0;  // first_visible_s counts only within this range
  explicit VisibilityCounter(const Scene& scene) : scene_(scene) {}
  void add(double t_s, const Firing& f);
  VisibilityFacts finish();

 private:
  const Scene& scene_;
  VisibilityFacts facts_;
  std::vector<int> blocked_;  // per scan
};

}  // namespace uavtrack::horizon
