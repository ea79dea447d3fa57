# What `uavtrack emulate` streams when it is given no capture and no suite: a quadrotor flying
# 4 m circles at 4 m/s, 8-16 m in front of the sensor, over open ground with a pole and a parked
# van, simulated point by point as the packets are sent and started again after ten laps. The
# daemon's default configuration (track.init_mode detect) finds it and tracks it.
# Built into the program (tools/horizon/CMakeLists.txt); `uavtrack sim --suite` reads it as well.
# Frame, units and the sensor block as in suite.yaml.

suite: emulator-demo
seed: 1
truth_rate_hz: 200
capture_t0_ns: 1767225600000000000

sensor:
  data_type: 2
  t0_ns: 1000000000
  pattern:
    fov_horizontal_deg: 81.7
    fov_vertical_deg: 25.1
    lines: 6
    azimuth_hz: 49.7
    elevation_hz: 4106.1163
    band_overlap: 1.0
    azimuth_phase_step: 0.1666667
    elevation_phase_step: 0.37
  noise:
    range_noise_m: 0.02
    angular_noise_deg: 0.05
    loss_probability: 0.01
    min_range_m: 0.5
    max_range_m: 260
    range_at_10_percent_m: 90
    false_alarm_probability: 0.0001
    reflectivity_noise: 2

scenes:
  yard:
    kind: field
    ground_z_m: -1.5
    reflectivity: {floor: 25}
    poles:
      - {x: 20, y: 6, radius_m: 0.15, height_m: 5, reflectivity: 55}
    boxes:
      - {x: 24, y: -5, yaw_deg: 10, size: [4.5, 1.9, 2.0], reflectivity: 70}
    people: []
    movers: []

tracks:
  - name: demo-circles
    description: ten laps of a 4 m circle at 4 m/s, 8-16 m away, 2 m above the ground
    scene: yard
    duration_s: 62.83   # ten laps of 2 pi 4 m / 4 m/s: the loop starts again where it ended
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [12, -4, 0.5]
        heading_deg: 0
        speed_mps: 4
        climb_mps: 0
        segments:
          - {kind: arc, duration_s: 62.83, radius_m: 4, turn: left}
