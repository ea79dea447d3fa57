#pragma once
// The paper's dual adaptive tracker: an adaptive sparse tracker (AST) and an adaptive dense tracker
// (ADT) over the same scan window, fused, with each window adapted to distance and speed. With one
// estimator and a fixed window it is the constant-window baseline.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/core/fusion.hpp"
#include "uavtrack/core/motion_noise.hpp"
#include "uavtrack/core/scan.hpp"
#include "uavtrack/core/scan_window.hpp"
#include "uavtrack/core/track_state.hpp"
#include "uavtrack/core/weighting.hpp"
#include "uavtrack/core/window_policy.hpp"

namespace uavtrack::core {

enum class MotionModel { kf_cv, ekf_ctrv };
enum class Estimators { both, ast_only, adt_only };

// How the fused estimate goes back to the two filters.
enum class Feedback {
  reseed_unmeasured,  // an estimator without a measurement this scan restarts from the fused one
  overwrite,          // both filters take the fused estimate every scan
  none,               // the fused estimate only centres the next search
};

struct DualTrackerConfig {
  MotionModel model = MotionModel::ekf_ctrv;
  Estimators estimators = Estimators::both;
  FusionMethod fusion = FusionMethod::ici;
  Feedback feedback = Feedback::reseed_unmeasured;
  WindowRange ast{1, 5};
  WindowRange adt{10, 50};
  int window_capacity = 50;          // scans kept
  double search_radius_m = 0.0;      // 0: half of window_policy.uav_size_m
  double search_sigma = 2.0;         // radius grows by this many sigmas of position uncertainty
  double max_search_radius_m = 1.0;  // ... up to this
  bool motion_compensated_search = true;
  bool lag_compensation = true;      // measurement observes the track tau seconds before the scan
  int min_points = 2;                // fewer gathered points: no measurement
  double gate_probability = 0.9999;  // chi-square (3 dof) gate of the measurement
  double lost_after_s = 1.0;         // no measurement for this long: the track is lost
  double cell_size_m = 0.5;          // voxel size of the per-scan index
  int bootstrap_scans = 20;          // EKF: scans on the CV filter before CTRV takes over
  // While a track runs, only points within this distance of it are indexed: they are all a search
  // can reach. 0 chooses it: with motion-compensated search each scan is searched near where the
  // track was when it arrived, so max_search_radius_m + 2 m (velocity error over the window);
  // without, the UAV's motion over the dense window is added (10 m/s * 0.5 s).
  double index_radius_m = 0.0;
  // A scan this much older than the previous one means the sensor clock restarted (reboot): the
  // window is emptied and the track continues on the new clock. Less: the scan is rejected.
  double clock_reset_s = 1.0;
  WeightingConfig weighting;
  MeasurementNoiseConfig noise;
  ProcessNoise process;
  InitialUncertainty initial;
  WindowPolicyConfig window_policy;
};

ConfigErrors validate(const DualTrackerConfig& c);

// The constant-window baseline: one estimator over the last `scans` scans.
DualTrackerConfig baseline_config(int scans, MotionModel model = MotionModel::kf_cv);

struct TrackerCounters {
  std::uint64_t scans = 0;
  std::uint64_t scans_rejected = 0;  // older than (or as old as) the previous scan
  std::uint64_t clock_resets = 0;    // scans far older than the previous: a restarted clock
  std::uint64_t gated_out = 0;       // measurements refused by the gate (either estimator)
  std::uint64_t tracks_started = 0;
  std::uint64_t tracks_lost = 0;
  PointCounters points;
};

class DualTracker {
 public:
  // Throws std::invalid_argument naming each bad parameter and its allowed range.
  explicit DualTracker(const DualTrackerConfig& config);
  ~DualTracker();
  DualTracker(DualTracker&&) noexcept;
  DualTracker& operator=(DualTracker&&) noexcept;

  // Starts (or restarts) the track at position p (sensor frame, m) with velocity v from the next
  // scan on. Returns false, changing nothing, when p or v is not finite.
  bool start(const Eigen::Vector3d& p, const Eigen::Vector3d& v = Eigen::Vector3d::Zero());
  // Drops the track; the scan window is kept.
  void reset();

  // One scan: window, prediction, gathering, updates, fusion, window adaptation. Never throws.
  TrackState step(const ScanView& scan) noexcept;

  const DualTrackerConfig& config() const;
  TrackerCounters counters() const;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavtrack::core
