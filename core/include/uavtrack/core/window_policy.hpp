#pragma once
// Adaptive window length: longer for a distant UAV (fewer points per scan), shorter for a fast one
// (motion blur), clamped to the tracker's range.

#include <string>

#include "uavtrack/core/config_error.hpp"

namespace uavtrack::core {

struct WindowRange {
  int min_scans = 1;
  int max_scans = 5;
};
ConfigErrors validate(const WindowRange& r, const std::string& prefix, int capacity);

struct WindowPolicyConfig {
  // N_4: points on the UAV in one scan at 4 m. 7.5: a 0.45 m quadrotor seen by the Horizon (the
  // simulator gives 7.49; the independent captures of 0.1-0.3 points per scan at 20-35 m give the
  // same through Eq. 5).
  double points_at_4m = 7.5;
  double min_points = 4.0;         // the window must still hold this many points at d_max
  double uav_size_m = 0.4;         // largest dimension of the UAV
  double max_blur_fraction = 0.5;  // motion over the window at most this fraction of the UAV size
  double scan_period_s = 0.01;
  bool speed_term = true;  // false: distance only, as in the paper's Eq. 4
  // The speed term never shortens a window below the scans that are expected to hold min_points
  // returns at the UAV's range (Eq. 5): a far UAV's few points are not thrown away for blur that
  // the motion-compensated search takes out.
  bool hold_min_points = true;
};
ConfigErrors validate(const WindowPolicyConfig& c, const std::string& prefix = "window_policy");

// N_d = 16 N_4 / d^2: points on the UAV per scan at distance d  (paper Eq. 5)
double points_at_distance(double points_at_4m, double distance_m);

// d_max: the distance at which I_max scans still yield min_points, from I_max N_d = min_points
// (paper Eq. 6): d_max = 4 sqrt(I_max N_4 / min_points).
double max_distance(const WindowPolicyConfig& c, const WindowRange& r);

// I = I_min + (I_max - I_min) d / d_max  (paper Eq. 4), unclamped.
double distance_window(const WindowRange& r, double distance_m, double d_max);

// Longest window whose motion blur speed * I * T stays within max_blur_fraction * uav_size.
double speed_window(const WindowPolicyConfig& c, double speed_mps);

// Scans expected to hold min_points returns at distance_m (Eq. 5).
double scans_for_min_points(const WindowPolicyConfig& c, double distance_m);

// The window length to use: min(Eq. 4, speed bound), at least scans_for_min_points when
// hold_min_points (never above Eq. 4), rounded, clamped to [I_min, I_max].
int window_length(const WindowPolicyConfig& c, const WindowRange& r, double distance_m,
                  double speed_mps);

}  // namespace uavtrack::core
