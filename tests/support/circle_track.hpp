#pragma once
// The short simulated track several replay tests share: 2 s of a UAV on a 5 m/s circle among
// clutter (synthetic scene, seed 5), written as DIR/c.pcap with its truth DIR/c.gt.tum (sensor
// frame); its track starts at (14, 0, 1.5). circle_track_tracker(): the tracker set for it.

#include <catch2/catch.hpp>

#include "synthetic_capture.hpp"
#include "temp_dir.hpp"

inline uavtrack::capture::SyntheticCaptureSpec circle_track_spec() {
  uavtrack::capture::SyntheticCaptureSpec spec;
  spec.stream.seed = 5;
  spec.stream.background_points = 2000;
  spec.trajectory = uavtrack::synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0);
  spec.seconds = 2.0;
  return spec;
}

inline uavtrack::core::DualTrackerConfig circle_track_tracker() {
  return uavtrack::synthetic::tracker_config_for(circle_track_spec().stream);
}

inline void write_circle_track(const TempDir& dir) {
  const uavtrack::capture::SyntheticCaptureSpec spec = circle_track_spec();
  REQUIRE(uavtrack::capture::write_synthetic_capture(spec, dir.file("c.pcap"), dir.file("c.gt.tum"))
              .ok);
}
