#include "uavtrack/horizon/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uavtrack::horizon {

double reflectance(std::uint8_t r) {
  if (r <= 150) return r / 150.0;
  return 1.0 + (r - 150) / 105.0 * 9.0;  // retro-reflectors: up to ten times a white target
}

double detection_range(const SensorNoiseConfig& c, std::uint8_t reflectivity,
                       double cos_incidence) {
  const double rho = reflectance(reflectivity) * std::max(0.0, cos_incidence);
  return std::min(c.max_range_m, c.range_at_10_percent_m * std::sqrt(rho / 0.1));
}

namespace {

// The return of a surface met at `range` along `dir` (measured direction), or nothing.
core::Point surface_point(const Eigen::Vector3d& dir, double range, std::uint8_t reflectivity,
                          std::uint8_t tag) {
  core::Point p;
  if (!(range > 0.0)) return p;
  p.x = static_cast<float>(range * dir.x());
  p.y = static_cast<float>(range * dir.y());
  p.z = static_cast<float>(range * dir.z());
  p.reflectivity = reflectivity;
  p.tag = tag;
  return p;
}

std::uint8_t dimmed_reflectivity(std::uint8_t r, double cos_inc, double noise) {
  const double dimmed = r * (0.6 + 0.4 * cos_inc) + noise;
  return static_cast<std::uint8_t>(std::clamp(std::lround(dimmed), 0L, 255L));
}

}  // namespace

Firing fire(const SensorNoiseConfig& c, const Scene& scene, const BeamAngles& angles, double t_s,
            Rng& rng, int returns) {
  Firing f;
  Ray ray;
  ray.direction = ScanPattern::direction(angles);
  // Draws are taken in a fixed order whatever happens, so one change of the scene does not
  // shift the noise of every later point.
  const double u_pass = rng.uniform();
  const double u_loss = rng.uniform();
  const double u_false = rng.uniform();
  const double n_range = rng.normal();
  const double n_az = rng.normal();
  const double n_el = rng.normal();
  const double n_refl = rng.normal();
  const SceneHit hit = scene.cast(ray, t_s, u_pass);
  f.uav_blocked = hit.uav_behind;
  const double cos_inc = std::abs(hit.normal.dot(ray.direction));
  const bool seen = hit.range >= c.min_range_m &&
                    hit.range <= detection_range(c, hit.reflectivity, cos_inc) &&
                    u_loss >= c.loss_probability;
  const double deg = std::numbers::pi / 180.0;
  BeamAngles measured = angles;
  measured.azimuth_rad += n_az * c.angular_noise_deg * deg;
  measured.elevation_rad += n_el * c.angular_noise_deg * deg;
  const Eigen::Vector3d dir = ScanPattern::direction(measured);
  double range = 0.0;
  std::uint8_t refl = 0, tag = 0;
  if (u_false < c.false_alarm_probability) {
    // Uniform in [min range, the surface or 30 m), with the false-alarm draw reused.
    const double far = std::min(seen ? hit.range : 30.0, 30.0);
    range =
        c.min_range_m + (u_false / c.false_alarm_probability) * std::max(0.0, far - c.min_range_m);
    refl = static_cast<std::uint8_t>(1 + (u_pass * 4.0));
    tag = kTagFirstReturn | kTagIntensityNoise;
  } else if (seen) {
    range = hit.range + n_range * c.range_noise_m;
    refl = dimmed_reflectivity(hit.reflectivity, cos_inc, n_refl * c.reflectivity_noise);
    tag = kTagFirstReturn;
    f.on_uav = hit.on_uav;
  }
  f.point = surface_point(dir, range, refl, tag);
  if (returns < 2) return f;

  // The second return: the surface behind a part that lets light through, else the same one.
  const double n_range2 = rng.normal();
  const double u_loss2 = rng.uniform();
  const double n_refl2 = rng.normal();
  const SceneHit behind = scene.cast(ray, t_s, 0.0);  // u = 0 passes every see-through part
  const bool through = behind.range > hit.range + 1e-6;
  const SceneHit& h2 = through ? behind : hit;
  const double cos2 = std::abs(h2.normal.dot(ray.direction));
  const bool seen2 = h2.range >= c.min_range_m &&
                     h2.range <= detection_range(c, h2.reflectivity, cos2) &&
                     u_loss2 >= c.loss_probability;
  if (seen2) {
    f.second =
        surface_point(dir, h2.range + n_range2 * c.range_noise_m,
                      dimmed_reflectivity(h2.reflectivity, cos2, n_refl2 * c.reflectivity_noise),
                      static_cast<std::uint8_t>(kTagFirstReturn + (through ? 0x10 : 0)));
    f.second_on_uav = h2.on_uav;
  }
  return f;
}

}  // namespace uavtrack::horizon
