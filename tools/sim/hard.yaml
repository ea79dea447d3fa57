# The hard suite: one track per failure class of a tracker on real data, each at the Horizon's
# point density (the simulator's scan pattern gives N_4 = 7.5 points per scan on a 0.45 m
# quadrotor at 4 m and N_d = 16 N_4 / d^2 beyond, the paper's Eq. 5): far and sparse UAVs
# (0.1 points per scan at 35 m), a dual-return sensor, hard stops and reversals, a dash, flights
# next to a pole, a wall and the ground, a tight spiral close in, lost datagrams and PTP time.
# `uavtrack sim --suite tools/sim/hard.yaml --out DIR`; the ground truth is the centre of the
# UAV's body. Frame, units and the sensor block as in suite.yaml.

suite: hard
seed: 1
truth_rate_hz: 200
capture_t0_ns: 1767225600000000000   # host clock of the first record (2026-01-01T00:00:00Z)

sensor:
  data_type: 2                 # extended Cartesian, the Horizon's single-return default
  t0_ns: 1000000000            # sensor clock at the track's t = 0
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
  field:        # open ground out to a building 48 m away, a few poles, a parked van, a walker
    kind: field
    ground_z_m: -1.5
    reflectivity: {floor: 25}
    poles:
      - {x: 26, y: -7, radius_m: 0.15, height_m: 6, reflectivity: 55}
      - {x: 18, y: 8, radius_m: 0.12, height_m: 4, reflectivity: 55}
      - {x: 40, y: 6, radius_m: 0.2, height_m: 8, reflectivity: 55}
    boxes:
      - {x: 48, y: 0, yaw_deg: 0, size: [6, 30, 7], reflectivity: 60}   # a building
      - {x: 22, y: -3, yaw_deg: 15, size: [4.5, 1.9, 2.0], reflectivity: 70}   # a van
    people:
      - {x: 15, y: 5, height_m: 1.8, reflectivity: 45}
    movers:
      - name: walker
        kind: person
        height_m: 1.7
        reflectivity: 45
        trajectory:
          start: [30, -10]
          heading_deg: 90
          speed_mps: 1.0
          segments:
            - {kind: arc, duration_s: 60, radius_m: 4.0, turn: left}

  hall:         # the suite's hall, with people and boxes
    kind: hall
    ground_z_m: -1.5
    walls: {min_xy: [-3, -16], max_xy: [48, 16], ceiling_z_m: 10}
    reflectivity: {floor: 30, walls: 100, ceiling: 80}
    poles:
      - {x: 34, y: -9, radius_m: 0.2, height_m: 10, reflectivity: 60}
      - {x: 22, y: -13, radius_m: 0.15, height_m: 6, reflectivity: 60}
    boxes:
      - {x: 6, y: 2.5, yaw_deg: 20, size: [1.2, 0.8, 0.8], reflectivity: 75}
      - {x: 17, y: -9, yaw_deg: 0, size: [2.0, 1.2, 1.0], reflectivity: 75}
    people:
      - {x: 16, y: 9, height_m: 1.75, reflectivity: 45}
    movers:
      - name: walker
        kind: person
        height_m: 1.8
        reflectivity: 45
        trajectory:
          start: [26, -12]
          heading_deg: 90
          speed_mps: 1.2
          segments:
            - {kind: arc, duration_s: 60, radius_m: 3.0, turn: left}

  yard-poles:   # two thin poles right next to a figure eight (see h04)
    kind: field
    ground_z_m: -1.5
    reflectivity: {floor: 25}
    poles:
      - {x: 10.9, y: 2.5, radius_m: 0.1, height_m: 5, reflectivity: 60}   # behind the far lobe
      - {x: 8.0, y: -5.4, radius_m: 0.1, height_m: 5, reflectivity: 60}    # beside the near lobe
    boxes:
      - {x: 14, y: 4, yaw_deg: 30, size: [1.0, 1.0, 1.0], reflectivity: 70}
    people: []
    movers: []

  wall-room:    # a long side wall 5 m to the right of the sensor
    kind: hall
    ground_z_m: -1.5
    walls: {min_xy: [-3, -5], max_xy: [40, 14], ceiling_z_m: 6}
    reflectivity: {floor: 30, walls: 90, ceiling: 80}
    poles: []
    boxes:
      - {x: 24, y: 3, yaw_deg: 0, size: [1.5, 1.0, 1.2], reflectivity: 75}
    people:
      - {x: 12, y: 6, height_m: 1.75, reflectivity: 45}
    movers: []

tracks:
  - name: h01-far-approach
    description: from 35 m straight in to 4 m while climbing 0.6 m, over open ground
    scene: field
    duration_s: 13.4
    known_start_s: 1.0           # at 35 m: 0.1 returns per scan, "first visible" only near 22 m
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [35, 3, -0.3]
        heading_deg: 0
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: approach, range_m: 20, speed_end_mps: 5, climb_end_mps: 0.1}
          - {kind: approach, range_m: 4, speed_end_mps: 0, climb_end_mps: 0}
          - {kind: hover, duration_s: 1}

  - name: h02-far-approach-dual
    description: the approach of h01 on the other side, the sensor in dual-return mode (data type 4)
    scene: field
    duration_s: 13.4
    known_start_s: 1.0
    sensor: {data_type: 4}
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [35, 6, -0.2]
        heading_deg: 0
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: approach, range_m: 20, speed_end_mps: 5, climb_end_mps: 0.1}
          - {kind: approach, range_m: 4, speed_end_mps: 0, climb_end_mps: 0}
          - {kind: hover, duration_s: 1}

  - name: h03-pass-reverse
    description: lateral passes at 6 m/s 13 m away, each ending in a stop and reversal at 7 m/s^2
    scene: hall
    duration_s: 10.5
    uav:
      span_m: 0.5
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [13, -7, 0.4]
        heading_deg: 90
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: hover, duration_s: 0.5}
          - {kind: line, duration_s: 0.857, speed_end_mps: 6}
          - {kind: line, duration_s: 1.5}
          - {kind: line, duration_s: 0.857, speed_end_mps: 0}
          - {kind: hover, duration_s: 0.05, heading_deg: 270}
          - {kind: line, duration_s: 0.857, speed_end_mps: 6}
          - {kind: line, duration_s: 1.5}
          - {kind: line, duration_s: 0.857, speed_end_mps: 0}
          - {kind: hover, duration_s: 0.05, heading_deg: 90}
          - {kind: line, duration_s: 0.857, speed_end_mps: 6}
          - {kind: line, duration_s: 1.5}
          - {kind: line, duration_s: 0.857, speed_end_mps: 0}
          - {kind: hover, duration_s: 0.3}

  - name: h04-figure-eight-poles
    description: a figure eight of two 2.5 m circles at 3.5 m/s whose far lobe passes 0.3 m in front of a pole and whose near lobe passes 0.3 m beside another (centre to pole surface)
    scene: yard-poles
    duration_s: 8.97
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [8, 0, -0.2]
        heading_deg: 0
        speed_mps: 3.5
        climb_mps: 0
        segments:
          - {kind: figure_eight, radius_m: 2.5, laps: 1}

  - name: h05-hover-dash
    description: a hover at 17 m, then a dash across the view at 6 m/s^2 to 9 m/s and a stop
    scene: hall
    duration_s: 7.8
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [14, -10, 0.5]
        heading_deg: 90
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: hover, duration_s: 2.5}
          - {kind: line, duration_s: 1.5, speed_end_mps: 9}
          - {kind: line, duration_s: 0.8}
          - {kind: line, duration_s: 1.5, speed_end_mps: 0}
          - {kind: hover, duration_s: 1.5}

  - name: h06-low-pass
    description: a pass 0.5 m above open ground (centre to ground), turning back nearer
    scene: field
    duration_s: 10.09
    uav:
      span_m: 0.4
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [13, -6, -1.0]
        heading_deg: 90
        speed_mps: 3
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 4}
          - {kind: arc, duration_s: 2.094, radius_m: 2, turn: left}
          - {kind: line, duration_s: 4}

  - name: h07-along-wall
    description: out and back along a wall at 3 m/s, the UAV's centre 0.5 m from the wall
    scene: wall-room
    duration_s: 12.0
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [7, -4.5, 0.0]
        heading_deg: 0
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 1, speed_end_mps: 3}
          - {kind: line, duration_s: 3.5}
          - {kind: line, duration_s: 1, speed_end_mps: 0}
          - {kind: hover, duration_s: 0.5, heading_deg: 180}
          - {kind: line, duration_s: 1, speed_end_mps: 3}
          - {kind: line, duration_s: 3.5}
          - {kind: line, duration_s: 1, speed_end_mps: 0}
          - {kind: hover, duration_s: 0.5}

  - name: h08-spiral
    description: a climbing spiral of 1.5 m radius at 3 m/s, 4.5-7.5 m away
    scene: hall
    duration_s: 10.0
    uav:
      span_m: 0.4
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [6, -1.5, -0.8]
        heading_deg: 0
        speed_mps: 3
        climb_mps: 0.15
        segments:
          - {kind: arc, duration_s: 10, radius_m: 1.5, turn: left}

  - name: h09-lossy-ptp
    description: turns at 3 m/s around 10 m with 5% of the datagrams lost and PTP timestamps
    scene: hall
    duration_s: 11.0
    sensor: {timestamp: ptp, t0_ns: 1767225637000000000, packet_loss: 0.05}
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [9, -5, 0.2]
        heading_deg: 90
        speed_mps: 3
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 1.5}
          - {kind: arc, duration_s: 1.5708, radius_m: 3, turn: right}
          - {kind: line, duration_s: 1}
          - {kind: arc, duration_s: 1, turn_rate_deg_s: 180}
          - {kind: line, duration_s: 1.5}
          - {kind: arc, duration_s: 2, turn_rate_deg_s: -90}
          - {kind: line, duration_s: 2.43}
