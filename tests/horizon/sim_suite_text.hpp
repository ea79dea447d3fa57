#pragma once
// A small suite for the tests: one hall, a UAV flying a fast line and one hovering.

#include <string>

// The suite's head: its name, seed 1, and the Horizon's sensor block (type 2, single return).
inline std::string suite_head_yaml(const std::string& name, const std::string& capture_t0_ns) {
  return "suite: " + name + "\nseed: 1\ntruth_rate_hz: 200\ncapture_t0_ns: " + capture_t0_ns +
         R"(
sensor:
  data_type: 2
  t0_ns: 1000000000
  pattern: {fov_horizontal_deg: 81.7, fov_vertical_deg: 25.1, lines: 6, azimuth_hz: 49.7,
            elevation_hz: 4106.1163, band_overlap: 1.0, azimuth_phase_step: 0.1666667,
            elevation_phase_step: 0.37}
  noise: {range_noise_m: 0.02, angular_noise_deg: 0.05, loss_probability: 0.01,
          min_range_m: 0.5, max_range_m: 260, range_at_10_percent_m: 90,
          false_alarm_probability: 0.0001, reflectivity_noise: 2}
)";
}

// A track's `uav:` block without its trajectory: the suite's 0.45 m quadrotor, nothing hidden.
inline const char* const kQuadrotorYaml = R"(    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
)";

inline std::string small_suite_yaml(const std::string& extra_track = "") {
  return suite_head_yaml("test", "1767225600000000000") + R"(scenes:
  hall:
    kind: hall
    ground_z_m: -1.5
    walls: {min_xy: [-3, -12], max_xy: [30, 12], ceiling_z_m: 6}
    reflectivity: {floor: 30, walls: 100, ceiling: 80}
    poles: [{x: 12, y: 5, radius_m: 0.1, height_m: 4, reflectivity: 60}]
    boxes: [{x: 6, y: -2, yaw_deg: 10, size: [1, 1, 1], reflectivity: 75}]
    people: [{x: 9, y: -4, height_m: 1.75, reflectivity: 45}]
    movers: []
tracks:
  - name: fast
    description: a lateral line at 8 m/s, 6 m away
    scene: hall
    duration_s: 1.0
)" + kQuadrotorYaml +
         R"(      trajectory:
        start: [6, -4, 0.2]
        heading_deg: 90
        speed_mps: 8
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 1.0}
)" + extra_track;
}
