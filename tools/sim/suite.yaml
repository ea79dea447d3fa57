# The ten-track suite, modelled on the variety of the paper's tracks T1-T10.
# `uavtrack sim --suite tools/sim/suite.yaml --out DIR` writes DIR/NAME.pcap, DIR/NAME.gt.tum and
# DIR/NAME.info.json for every track. Every parameter is written out; units are in the key names.
# Frame: the sensor's (x forward, y left, z up), the sensor at the origin 1.5 m above the floor.
# Headings: degrees from +x towards +y (0 = away from the sensor, 180 = towards it).

suite: paper-like-ten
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
    azimuth_hz: 49.7           # horizontal triangle sweep of every line
    elevation_hz: 4106.1163    # within each line's band: 49.7 * (82 + 0.618...), never closes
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
  hall:
    kind: hall
    ground_z_m: -1.5
    walls: {min_xy: [-3, -16], max_xy: [48, 16], ceiling_z_m: 10}
    reflectivity: {floor: 30, walls: 100, ceiling: 80}
    poles:
      - {x: 34, y: -9, radius_m: 0.2, height_m: 10, reflectivity: 60}
      - {x: 34, y: 9, radius_m: 0.2, height_m: 10, reflectivity: 60}
      - {x: 22, y: -13, radius_m: 0.15, height_m: 6, reflectivity: 60}
    boxes:
      - {x: 6, y: 2.5, yaw_deg: 20, size: [1.2, 0.8, 0.8], reflectivity: 75}
      - {x: 15, y: -6, yaw_deg: 0, size: [2.0, 1.2, 1.0], reflectivity: 75}
      - {x: 28, y: 6, yaw_deg: -35, size: [1.5, 1.5, 1.5], reflectivity: 75}
    people:
      - {x: 13, y: -9, height_m: 1.75, reflectivity: 45}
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

  hall-pole:   # the hall with a thick pole between the sensor and the track of t09
    kind: hall
    ground_z_m: -1.5
    walls: {min_xy: [-3, -16], max_xy: [48, 16], ceiling_z_m: 10}
    reflectivity: {floor: 30, walls: 100, ceiling: 80}
    poles:
      - {x: 6, y: 0, radius_m: 0.25, height_m: 10, reflectivity: 60}
      - {x: 34, y: -9, radius_m: 0.2, height_m: 10, reflectivity: 60}
    boxes:
      - {x: 15, y: -6, yaw_deg: 0, size: [2.0, 1.2, 1.0], reflectivity: 75}
    people: []
    movers: []

  corridor:    # narrow: walls 4 m either side, low ceiling, clutter along the flight
    kind: hall
    ground_z_m: -1.5
    walls: {min_xy: [-3, -4], max_xy: [30, 4], ceiling_z_m: 3}
    reflectivity: {floor: 30, walls: 100, ceiling: 80}
    # Beside t10's path (y = 3): the poles' surfaces 0.37 and 0.32 m from the UAV's centre, the
    # box's side 0.3 m from it.
    poles:
      - {x: 9, y: 3.45, radius_m: 0.08, height_m: 4.5, reflectivity: 60}
      - {x: 13, y: 2.6, radius_m: 0.08, height_m: 4.5, reflectivity: 60}
    boxes:
      - {x: 10.5, y: 3.6, yaw_deg: 0, size: [0.8, 0.6, 0.6], reflectivity: 75}
      - {x: 7, y: -3, yaw_deg: 10, size: [1.0, 1.0, 1.2], reflectivity: 75}
    people:
      - {x: 12, y: 1.8, height_m: 1.7, reflectivity: 45}
    movers:
      - name: cart
        kind: box
        size: [0.8, 0.5, 0.9]
        reflectivity: 70
        trajectory:
          start: [16, -2]
          heading_deg: 90
          speed_mps: 0.6
          segments:
            - {kind: arc, duration_s: 60, radius_m: 1.5, turn: left}

tracks:
  - name: t01-slow-straight-hover
    description: slow straight flight across the view at 10 m, stop, hover
    scene: hall
    duration_s: 12
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [10, -4, 0.3]
        heading_deg: 90
        speed_mps: 1.0
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 6}
          - {kind: line, duration_s: 1, speed_end_mps: 0}
          - {kind: hover, duration_s: 5}

  - name: t02-fast-pass
    description: straight passes at up to 9 m/s at 18 m, stopping and reversing
    scene: hall
    duration_s: 10.3
    uav:
      span_m: 0.5
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [18, -12, 0.8]
        heading_deg: 90
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: hover, duration_s: 0.5}
          - {kind: line, duration_s: 2.0, speed_end_mps: 9}
          - {kind: line, duration_s: 0.8}
          - {kind: line, duration_s: 1.6, speed_end_mps: 0}
          - {kind: hover, duration_s: 1.0, heading_deg: 270}
          - {kind: line, duration_s: 2.0, speed_end_mps: 9}
          - {kind: line, duration_s: 0.8}
          - {kind: line, duration_s: 1.6, speed_end_mps: 0}

  - name: t03-circle
    description: two laps of a 4 m circle at 4 m/s, 8-16 m away
    scene: hall
    duration_s: 12.5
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
          - {kind: arc, duration_s: 12.5, radius_m: 4, turn: left}

  - name: t04-fast-circle
    description: a 6 m circle at 8 m/s, 10-22 m away, with a climb
    scene: hall
    duration_s: 11.5
    uav:
      span_m: 0.55
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [16, -6, 0.2]
        heading_deg: 0
        speed_mps: 8
        climb_mps: 0
        segments:
          - {kind: arc, duration_s: 4, radius_m: 6, turn: left}
          - {kind: arc, duration_s: 2, radius_m: 6, turn: left, climb_end_mps: 0.3}
          - {kind: arc, duration_s: 5.5, radius_m: 6, turn: left, climb_end_mps: 0}

  - name: t05-figure-eight
    description: one figure eight of two 3 m circles at 3 m/s, 7-13 m away
    scene: hall
    duration_s: 12.5
    uav:
      span_m: 0.4
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [10, 0, 0.4]
        heading_deg: 0
        speed_mps: 3
        climb_mps: 0
        segments:
          - {kind: figure_eight, radius_m: 3, laps: 1}

  - name: t06-turns
    description: straight flight into a curve, then sharp turns (90 and 180 degrees, up to 180 deg/s)
    scene: hall
    duration_s: 12.8
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [9, -6, 0.4]
        heading_deg: 90
        speed_mps: 3
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 1.5}
          - {kind: arc, duration_s: 1.5708, radius_m: 3, turn: right}
          - {kind: line, duration_s: 1}
          - {kind: arc, duration_s: 1, turn_rate_deg_s: 180}
          - {kind: line, duration_s: 1}
          - {kind: arc, duration_s: 0.75, turn_rate_deg_s: -120}
          - {kind: line, duration_s: 1, speed_end_mps: 1}
          - {kind: arc, duration_s: 2, turn_rate_deg_s: 90}
          - {kind: line, duration_s: 3, speed_end_mps: 3}

  - name: t07-approach-retreat
    description: from 40 m straight in to 3 m at up to 8 m/s, hover, and back out to 15 m
    scene: hall
    duration_s: 14
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [40, 1.0, 0.3]
        heading_deg: 178.5677
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: approach, range_m: 12, speed_end_mps: 8}
          - {kind: approach, range_m: 3, speed_end_mps: 0}
          - {kind: hover, duration_s: 1}
          - {kind: retreat, range_m: 15, speed_end_mps: 6}

  - name: t08-climb-descent
    description: climbs and descents of up to 1.2 m/s while flying a zig-zag at 2 m/s
    scene: hall
    duration_s: 12
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [14, -4, -0.6]
        heading_deg: 90
        speed_mps: 2
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 2, climb_end_mps: 1.2}
          - {kind: line, duration_s: 1, climb_end_mps: 0}
          - {kind: arc, duration_s: 2, turn_rate_deg_s: 90}
          - {kind: line, duration_s: 2, climb_end_mps: -1.2}
          - {kind: line, duration_s: 1, climb_end_mps: 0}
          - {kind: arc, duration_s: 2, turn_rate_deg_s: -90, climb_end_mps: 0.8}
          - {kind: line, duration_s: 2, climb_end_mps: 0}

  - name: t09-pole-occlusion
    description: lateral flight at 14 m behind a 0.5 m pole at 6 m (about 0.5 s fully hidden)
    scene: hall-pole
    duration_s: 11
    uav:
      span_m: 0.45
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [14, -5, 0.3]
        heading_deg: 90
        speed_mps: 1.5
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 7}
          - {kind: arc, duration_s: 4, radius_m: 2, turn: left}

  - name: t10-near-clutter
    description: low flight (0.5 m above the floor) along a corridor wall past poles, a box, a person
    scene: corridor
    duration_s: 12
    uav:
      span_m: 0.35
      body_reflectivity: 20
      rotor_reflectivity: 12
      rotor_pass_probability: 0.7
      hidden: []
      trajectory:
        start: [6, 3.0, -1.0]
        heading_deg: 0
        speed_mps: 0
        climb_mps: 0
        segments:
          - {kind: line, duration_s: 2, speed_end_mps: 2}
          - {kind: line, duration_s: 2}
          - {kind: line, duration_s: 1, speed_end_mps: 0}
          - {kind: hover, duration_s: 1.5, heading_deg: 180}
          - {kind: line, duration_s: 2, speed_end_mps: 2}
          - {kind: line, duration_s: 2.5, climb_end_mps: 0.3}
          - {kind: line, duration_s: 1, speed_end_mps: 0, climb_end_mps: 0}
