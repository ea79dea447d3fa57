#pragma once
// Parameters shared by the motion models: process-noise densities and the uncertainty of a new
// track.

#include <string>

#include "uavtrack/core/config_error.hpp"

namespace uavtrack::core {

// Spectral densities of continuous white-noise accelerations.
struct ProcessNoise {
  double accel = 2.0;           // horizontal (KF) or along-track (EKF) acceleration, m^2/s^3
  double yaw_accel = 1.0;       // yaw acceleration (EKF), rad^2/s^5
  double vertical_accel = 2.0;  // vertical acceleration, m^2/s^3
};
ConfigErrors validate(const ProcessNoise& c, const std::string& prefix = "process_noise");

// One-sigma uncertainty given to a track when it starts.
struct InitialUncertainty {
  double position_m = 0.1;
  double velocity_mps = 3.0;
  double yaw_rad = 3.14159;
  double yaw_rate_radps = 1.0;
};
ConfigErrors validate(const InitialUncertainty& c, const std::string& prefix = "initial");

// Discrete covariance of (position, velocity) along one axis under white acceleration of
// density q over dt: q [dt^3/3, dt^2/2; dt^2/2, dt].
struct AxisNoise {
  double pp, pv, vv;
};
inline AxisNoise white_acceleration_noise(double q, double dt) {
  return {q * dt * dt * dt / 3.0, q * dt * dt / 2.0, q * dt};
}

}  // namespace uavtrack::core
