#pragma once
// What the Horizon reports for one firing (pure: no I/O): the scan pattern gives the beam, the
// scene the surface it meets, and this model turns that into a return or a no-return point.
//
// - Detection: the range at which a target is still seen grows with the square root of its
//   reflectance (the published 90 m at 10 %, 130 m at 20 %, 260 m at 80 % fit 90 * sqrt(rho/0.1)
//   to within 2 %), with rho the reflectance times the cosine of the incidence angle. Beyond it,
//   closer than the minimum range, or lost with loss_probability: no return.
// - A return: range noise (normal, range_noise_m), angular noise (normal, angular_noise_deg, on
//   azimuth and elevation), reflectivity on the Livox scale (0-150 diffuse 0-100 %, 151-255
//   retro-reflective) from the surface, dimmed at grazing incidence, with a little noise.
// - No return: (0, 0, 0), reflectivity 0, tag 0, as the real sensor sends.
// - False alarms (false_alarm_probability per firing): a faint point at a random range short of
//   the surface, tagged as intensity noise.
// - Dual return (two returns per firing): the first return as above, and a second one. Where the
//   beam met a part that lets light through (a rotor disc), the second is the surface behind it;
//   elsewhere it is the same surface measured again (its own range noise): a single target gives
//   two returns, so the UAV returns twice the points. Its draws come after the first return's,
//   so a single-return capture is the same with or without this model.
// Tag byte (protocol §4.5): bits 5-4 the return number, 1 for the first object; bits 3-2 = 01 for
// a false alarm (high confidence of intensity noise); spatial-noise bits 1-0 are left 0.

#include <cstdint>

#include "uavtrack/core/point.hpp"
#include "uavtrack/horizon/rng.hpp"
#include "uavtrack/horizon/scan_pattern.hpp"
#include "uavtrack/horizon/scene.hpp"

namespace uavtrack::horizon {

struct SensorNoiseConfig {
  double range_noise_m = 0.02;
  double angular_noise_deg = 0.05;
  double loss_probability = 0.01;
  double min_range_m = 0.5;
  double max_range_m = 260.0;
  double range_at_10_percent_m = 90.0;  // detection range of a 10 % target
  double false_alarm_probability = 1e-4;
  double reflectivity_noise = 2.0;  // 1 sigma, Livox units
};

inline constexpr std::uint8_t kTagFirstReturn = 0x10;
inline constexpr std::uint8_t kTagIntensityNoise = 0x04;

struct Firing {
  core::Point point;    // (0, 0, 0) for no return; t_ns left to the caller
  core::Point second;   // dual return only: the second return, or (0, 0, 0)
  bool on_uav = false;  // the return is on the UAV
  bool second_on_uav = false;
  bool uav_blocked = false;  // the beam would have met the UAV but something nearer blocked it
};

// Reflectance (0..1, above 1 for retro-reflectors) of a Livox reflectivity value.
double reflectance(std::uint8_t reflectivity);
// Detection range for a surface of this reflectivity met at this incidence cosine.
double detection_range(const SensorNoiseConfig& c, std::uint8_t reflectivity, double cos_incidence);

// One firing along `angles` at t_s; returns: 1, or 2 for the dual-return data types.
Firing fire(const SensorNoiseConfig& c, const Scene& scene, const BeamAngles& angles, double t_s,
            Rng& rng, int returns = 1);

}  // namespace uavtrack::horizon
