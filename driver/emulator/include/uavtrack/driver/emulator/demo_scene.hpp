#pragma once
// A cheap point feed for the pipeline benchmark and the emulator's tests: a ground plane and a
// small target moving on a horizontal circle in front of the sensor, scanned with a Horizon-like
// pattern over its field of view (81.7 x 25.1 degrees). `uavtrack emulate` streams the
// simulator's flight instead (tools/sim/emulator-demo.yaml).

#include "uavtrack/driver/emulator/packet_feed.hpp"

namespace uavtrack::driver::emulator {

struct DemoSceneConfig {
  double sensor_height_m = 1.5;     // ground plane at z = -sensor_height_m
  double circle_center_x_m = 12.0;  // centre of the target's circle, sensor frame
  double circle_center_y_m = 0.0;
  double circle_center_z_m = 0.5;
  double circle_radius_m = 3.0;
  double circle_period_s = 10.0;
  double target_radius_m = 0.4;  // the target is a sphere
  double max_range_m = 90.0;
};

class DemoScene final : public PointFeed {
 public:
  explicit DemoScene(DemoSceneConfig config = {}) : config_(config) {}
  void fill(const PointRequest& request, std::span<core::Point> out) override;

  // Centre of the target at sensor time t_ns.
  void target_at(core::TimeNs t_ns, double& x, double& y, double& z) const;

 private:
  DemoSceneConfig config_;
};

}  // namespace uavtrack::driver::emulator
