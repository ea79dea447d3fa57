#include "uavtrack/detect/ground_clearance.hpp"

#include <cmath>

namespace uavtrack::detect {

core::ConfigErrors validate(const GroundClearanceConfig& c) {
  core::ConfigErrors e;
  core::check_range(e, "min_clearance_m", c.min_clearance_m, 0.0, 100.0);
  core::check_range(e, "search_m", c.search_m, 0.0, 100.0);
  return e;
}

std::optional<double> clearance_above_ground(const RangeImage& image, const Detection& d,
                                             double search_m) {
  const double bottom = d.position.z() - 0.5 * d.extent.z();
  const double r2 = search_m * search_m;
  std::optional<double> lowest;
  for (const core::Point& p : image.points()) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (p.x == 0.0F && p.y == 0.0F && p.z == 0.0F) continue;  // a no-return, not a place
    const double dx = p.x - d.position.x(), dy = p.y - d.position.y();
    if (dx * dx + dy * dy > r2 || (lowest && p.z >= *lowest)) continue;
    int u = 0, v = 0;
    if (image.project(p.x, p.y, p.z, u, v) && d.box.rect.contains(u, v)) continue;
    lowest = p.z;
  }
  if (!lowest || *lowest >= bottom) return std::nullopt;
  return bottom - *lowest;
}

bool clear_of_ground(const RangeImage& image, const Detection& d, const GroundClearanceConfig& c) {
  if (c.min_clearance_m <= 0.0) return true;
  const auto clearance = clearance_above_ground(image, d, c.search_m);
  return !clearance || *clearance >= c.min_clearance_m;
}

}  // namespace uavtrack::detect
