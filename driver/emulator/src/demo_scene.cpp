#include "uavtrack/driver/emulator/demo_scene.hpp"

#include <cmath>
#include <numbers>

namespace uavtrack::driver::emulator {

namespace {

constexpr double kHalfFovHRad = 40.85 * std::numbers::pi / 180.0;
constexpr double kHalfFovVRad = 12.55 * std::numbers::pi / 180.0;
constexpr double kAzimuthHz = 37.0;      // slow horizontal sweep
constexpr double kElevationHz = 1013.0;  // fast vertical oscillation
constexpr int kLines = 6;
constexpr std::uint8_t kTagFirstReturn = 0x10;  // return number 1 (tag bits 5-4)

}  // namespace

void DemoScene::target_at(core::TimeNs t_ns, double& x, double& y, double& z) const {
  const double t = static_cast<double>(t_ns) * 1e-9;
  const double angle = 2.0 * std::numbers::pi * t / config_.circle_period_s;
  x = config_.circle_center_x_m + config_.circle_radius_m * std::cos(angle);
  y = config_.circle_center_y_m + config_.circle_radius_m * std::sin(angle);
  z = config_.circle_center_z_m;
}

void DemoScene::fill(const PointRequest& request, std::span<core::Point> out) {
  const std::size_t returns = request.returns_per_record == 0 ? 1 : request.returns_per_record;
  double cx = 0;
  double cy = 0;
  double cz = 0;
  target_at(request.time_ns, cx, cy, cz);  // the target barely moves within one packet
  const double c2 = cx * cx + cy * cy + cz * cz;
  const double r2 = config_.target_radius_m * config_.target_radius_m;
  for (std::size_t i = 0; i < request.records && i * returns < out.size(); ++i) {
    const double t = static_cast<double>(request.time_ns + static_cast<std::int64_t>(i) *
                                                               request.record_interval_ns) *
                     1e-9;
    const double line = static_cast<double>(static_cast<int>(i) % kLines) / kLines;
    const double az = kHalfFovHRad * std::sin(2.0 * std::numbers::pi * kAzimuthHz * t + line);
    const double el = kHalfFovVRad * std::sin(2.0 * std::numbers::pi * (kElevationHz * t + line));
    const double dx = std::cos(el) * std::cos(az);
    const double dy = std::cos(el) * std::sin(az);
    const double dz = std::sin(el);

    double range = config_.max_range_m + 1.0;
    std::uint8_t reflectivity = 0;
    if (dz < -1e-6) {
      const double s = -config_.sensor_height_m / dz;
      if (s < range) {
        range = s;
        reflectivity = 20;
      }
    }
    const double b = dx * cx + dy * cy + dz * cz;
    const double disc = b * b - c2 + r2;
    if (disc >= 0.0) {
      const double s = b - std::sqrt(disc);
      if (s > 0.0 && s < range) {
        range = s;
        reflectivity = 120;
      }
    }
    if (range > config_.max_range_m) continue;  // no return: stays (0, 0, 0)
    core::Point& p = out[i * returns];
    p.x = static_cast<float>(dx * range);
    p.y = static_cast<float>(dy * range);
    p.z = static_cast<float>(dz * range);
    p.reflectivity = reflectivity;
    p.tag = kTagFirstReturn;
  }
}

}  // namespace uavtrack::driver::emulator
