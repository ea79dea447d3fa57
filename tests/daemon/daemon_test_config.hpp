#pragma once
// The configuration both daemon tests give `uavtrack run`: loopback device binds, the track
// started at a known position, LCM's UDP multicast (kept inside the test's namespace), and the
// tracker set for the synthetic flight (synthetic::tracker_config_for: its N_4, no body-centre
// correction for its symmetric UAV).

#include <Eigen/Core>
#include <sstream>
#include <string>

namespace uavtrack::daemon_test {

constexpr const char* kLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

inline std::string position_start_config(const Eigen::Vector3d& start) {
  std::ostringstream y;
  y << "device:\n  broadcast_bind: 127.0.0.1\n  host_bind: 127.0.0.1\n"
    << "track:\n  init_mode: position\n  start_position: [" << start.x() << ", " << start.y()
    << ", " << start.z() << "]\n"
    << "tracker:\n  body_offset_m: 0.0\n  window_policy:\n    points_at_4m: 40.0\n"
    << "lcm:\n  url: " << kLcmUrl << "\n";
  return y.str();
}

}  // namespace uavtrack::daemon_test
