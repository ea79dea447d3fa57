#pragma once
// The paper's dual adaptive tracker: an adaptive sparse tracker (AST) and an adaptive dense tracker
// (ADT) over the same scan window, fused, with each window adapted to distance and speed. With one
// estimator and a fixed window it is the constant-window baseline.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/core/fusion.hpp"
#include "uavtrack/core/imm.hpp"
#include "uavtrack/core/motion_noise.hpp"
#include "uavtrack/core/scan.hpp"
#include "uavtrack/core/scan_window.hpp"
#include "uavtrack/core/static_scene.hpp"
#include "uavtrack/core/track_state.hpp"
#include "uavtrack/core/weighting.hpp"
#include "uavtrack/core/window_policy.hpp"

namespace uavtrack::core {

// kf_cv and ekf_ctrv are the paper's; imm: straight, turning and manoeuvring modes over constant
// turn rate and velocity in Cartesian velocity (imm.hpp).
enum class MotionModel { kf_cv, ekf_ctrv, imm };
enum class Estimators { both, ast_only, adt_only };

// How a tracker turns the points of its search region into a measurement.
enum class Association {
  sphere_mean,  // the weighted mean of every point in the search sphere (the paper)
  uav_mode,     // the weighted mean of the UAV-sized group nearest the prediction (uav_mode.hpp)
};

// When a track without measurements is declared lost.
enum class Lifecycle {
  fixed,            // after lost_after_s (the paper's implementation has no rule; 1 s here)
  expected_points,  // once lost_after_points returns were expected at the track's range (Eq. 5)
};

// How the fused estimate goes back to the two filters.
enum class Feedback {
  reseed_unmeasured,  // an estimator without a measurement this scan restarts from the fused one
  overwrite,          // both filters take the fused estimate every scan
  none,               // the fused estimate only centres the next search
};

struct DualTrackerConfig {
  MotionModel model = MotionModel::imm;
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
  double lost_after_s = 1.0;         // no measurement for this long: the track is lost ...
  Lifecycle lifecycle = Lifecycle::expected_points;
  // ... or, with expected_points, longer: until this many returns on the UAV were expected since
  // its last measurement (Eq. 5 at its range: 20 is 0.2 s at 4 m, 2 s at 35 m), up to
  // max_lost_after_s.
  double lost_after_points = 20.0;
  double max_lost_after_s = 5.0;
  Association association = Association::uav_mode;
  double mode_margin_m = 0.05;  // uav_mode: kernel radius = half the UAV's size + this
  // Points of the static scene learnt online (static_scene.hpp) and of the ground under the track
  // are not gathered; the scene is learnt whatever this says (the detector reads it too).
  bool static_mask = true;
  double ground_margin_m = 0.15;  // points up to this high above the ground are ground
  // Points this close to the track are not learnt into the static scene (a hovering UAV would
  // become background); 0: the UAV's size.
  double exclusion_radius_m = 0.0;
  StaticSceneConfig scene;
  // A track has settled on the background, and ends (the detector may start again), when for
  // background_end_s most (background_share) of its chosen points lie in voxels the static scene
  // saw in many bins (a surface: points near the tracked UAV are never learnt), or its centre sits
  // within ground_margin_m of the ground. 0: never.
  double background_end_s = 0.3;
  double background_share = 0.8;
  // Body-centre correction: the LiDAR sees the near side of the UAV, so the mean of its points
  // lies short of the body centre along the line of sight. The measurement is moved by
  // body_offset_m along the line of sight (unset: body_offset_fraction of the UAV's size) and by
  // body_offset_vertical_m upwards. `uavtrack calibrate` fits both from a capture with truth.
  std::optional<double> body_offset_m;
  double body_offset_fraction = 0.1;
  double body_offset_vertical_m = 0.0;
  double cell_size_m = 0.5;  // voxel size of the per-scan index
  int bootstrap_scans = 20;  // EKF: scans on the CV filter before CTRV takes over
  // While a track runs, only points within this distance of it are indexed: they are all a search
  // can reach. 0 chooses it: with motion-compensated search each scan is searched near where the
  // track was when it arrived, so max_search_radius_m + 2 m (velocity error over the window);
  // without, the UAV's motion over the dense window is added (10 m/s * 0.5 s).
  double index_radius_m = 0.0;
  // Index each scan as it arrives rather than when first gathered (ScanWindow): live, the scan a
  // track starts on then indexes no backlog of the scans kept while waiting, and stalls no state.
  // The states are the same either way. Not a configuration key.
  bool index_on_push = false;
  // A scan this much older than the previous one means the sensor clock restarted (reboot): the
  // window is emptied and the track continues on the new clock. Less: the scan is rejected.
  double clock_reset_s = 1.0;
  WeightingConfig weighting;
  MeasurementNoiseConfig noise;
  ProcessNoise process;
  InitialUncertainty initial;
  WindowPolicyConfig window_policy;
  ImmConfig imm;
};

ConfigErrors validate(const DualTrackerConfig& c);

// The constant-window baseline: one estimator over the last `scans` scans.
DualTrackerConfig baseline_config(int scans, MotionModel model = MotionModel::kf_cv);

// The tracker as the paper describes it, on top of c: the mean of the search sphere, no static
// scene, no body-centre correction, a fixed time to loss, no manoeuvre adaptation.
DualTrackerConfig paper_method(DualTrackerConfig c);

// The body-centre offset along the line of sight that c applies, m.
double body_offset(const DualTrackerConfig& c);

struct TrackerCounters {
  std::uint64_t scans = 0;
  std::uint64_t scans_rejected = 0;  // older than (or as old as) the previous scan
  std::uint64_t clock_resets = 0;    // scans far older than the previous: a restarted clock
  std::uint64_t gated_out = 0;       // measurements refused by the gate (either estimator)
  std::uint64_t tracks_started = 0;
  std::uint64_t tracks_lost = 0;      // all reasons below
  std::uint64_t lost_no_points = 0;   // no measurement for longer than the lifecycle allows
  std::uint64_t lost_background = 0;  // settled on static structure or the ground
  std::uint64_t lost_diverged = 0;    // the filter's state or covariance stopped being finite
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
  // The static scene the tracker learns (shared with the detector, which only reads it).
  const StaticScene& scene() const;
  // While held, scans without a track are kept instead of learnt into the scene, so that a
  // detector on another thread may read scene() meanwhile; releasing learns them in their order,
  // leaving the scene as if never held. start() and a scan with a track release first.
  void hold_scene_learning();
  void release_scene_learning();

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavtrack::core
