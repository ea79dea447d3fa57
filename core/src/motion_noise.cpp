#include "uavtrack/core/motion_noise.hpp"

namespace uavtrack::core {

ConfigErrors validate(const ProcessNoise& c, const std::string& prefix) {
  ConfigErrors e;
  check_range(e, prefix + ".accel", c.accel, 0.0, 1e4);
  check_range(e, prefix + ".yaw_accel", c.yaw_accel, 0.0, 1e4);
  check_range(e, prefix + ".vertical_accel", c.vertical_accel, 0.0, 1e4);
  return e;
}

ConfigErrors validate(const InitialUncertainty& c, const std::string& prefix) {
  ConfigErrors e;
  check_range(e, prefix + ".position_m", c.position_m, 1e-4, 100.0);
  check_range(e, prefix + ".velocity_mps", c.velocity_mps, 1e-4, 100.0);
  check_range(e, prefix + ".yaw_rad", c.yaw_rad, 1e-4, 10.0);
  check_range(e, prefix + ".yaw_rate_radps", c.yaw_rate_radps, 1e-4, 100.0);
  return e;
}

}  // namespace uavtrack::core
