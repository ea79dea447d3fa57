# uavtrack configuration: every key with its default. `uavtrack run --check-config` checks this
# file (an unknown key, a wrong type or an out-of-range value stops the daemon with the file, line,
# key and expected form); `--set KEY=VALUE` overrides one key, e.g. --set tracker.model=kf_cv.
# Keys left out keep their defaults.

# The Livox Horizon and the host's sockets (Livox SDK v1 protocol).
device:
  # Connect only to the device with this broadcast code (up to 15 letters and digits, printed on
  # the device); "": the first device heard. After the first connection the daemon stays with it.
  broadcast_code: ""
  # Connect only to a device at this IPv4 address; "": any address.
  device_ip: ""
  # Host address announced to the device; "": the local address the host uses towards it.
  host_ip: ""
  # Where the device's broadcasts are received: address and UDP port (0-65535).
  broadcast_bind: 0.0.0.0
  broadcast_port: 55000
  # Address of the command and data sockets.
  host_bind: 0.0.0.0
  # UDP port of the command socket (0: any free port, announced to the device).
  cmd_port: 55501
  # UDP port of the data socket: point packets, and IMU packets (0: any free port). Not cmd_port.
  data_port: 56001
  # Ask the device for IMU packets (200 Hz): true or false.
  imu: true
  # Receive buffer asked for the data socket, bytes [65536, 1073741824].
  receive_buffer_bytes: 8388608
  # No answer to heartbeats for this long: the device is lost, s [1, 600].
  heartbeat_timeout_s: 3.0
  # Streaming and no data for this long: the device is lost, s [0.05, 600].
  data_timeout_s: 1.0

# Cutting the point stream into scans by sensor time.
scan:
  # Scan period, s [0.0001, 1]; the Horizon's scan pattern repeats every 0.01 s (100 Hz).
  period_s: 0.01
  # A silence up to this many scans is filled with empty scans; longer counts as a clock jump
  # [0, 100000].
  max_gap_scans: 100

# The queue between the ingest thread and the tracker thread.
pipeline:
  # Point blocks (one packet each) the queue holds [16, 1048576]; 4096 is about 1.6 s of data.
  ring_blocks: 4096

# The dual tracker: an adaptive sparse tracker (AST) and an adaptive dense tracker (ADT) over the
# same scan window, fused.
tracker:
  # Motion model: ekf_ctrv (constant turn rate and velocity, 3D) or kf_cv (constant velocity).
  model: ekf_ctrv
  # Estimators that run: both, ast_only or adt_only.
  estimators: both
  # Fusion of the two estimates: ici (inverse covariance intersection), mean or weighted.
  fusion: ici
  # How the fused estimate goes back to the filters: reseed_unmeasured (an estimator without a
  # measurement this scan restarts from it), overwrite (both take it every scan) or none.
  feedback: reseed_unmeasured
  # Window length range of each tracker, scans [1, window_capacity], min_scans <= max_scans.
  ast:
    min_scans: 1
    max_scans: 5
  adt:
    min_scans: 10
    max_scans: 50
  # Scans kept in the window [1, 1000].
  window_capacity: 50
  # Search radius around the predicted position, m [0, 10]; 0: half of window_policy.uav_size_m.
  search_radius_m: 0.0
  # The radius grows by this many sigmas of the position uncertainty [0, 10] ...
  search_sigma: 2.0
  # ... up to this radius, m [0.01, 20].
  max_search_radius_m: 1.0
  # Search each older scan where the track was at its time: true or false.
  motion_compensated_search: true
  # The measurement observes the track at the points' mean age, not the scan time: true or false.
  lag_compensation: true
  # Fewer gathered points than this: no measurement [1, 100000].
  min_points: 2
  # Probability of the chi-square (3 dof) gate on each measurement [0.5, 1).
  gate_probability: 0.9999
  # No measurement for this long: the track is lost, s [0, 3600].
  lost_after_s: 1.0
  # Voxel size of each scan's index, m [0.05, 10].
  cell_size_m: 0.5
  # EKF: scans on the constant-velocity filter before CTRV takes over [0, 10000].
  bootstrap_scans: 20
  # Only points within this distance of the track are indexed, m [0, 10000]; 0: chosen from
  # max_search_radius_m and the window.
  index_radius_m: 0.0
  # Time-decay weights of the gathered points.
  weighting:
    # exponential (w = exp(-gamma age)), linear or none.
    decay: exponential
    # Decay rate gamma, 1/s [0, 1000].
    gamma_per_s: 10.0
  # Measurement noise of the weighted-mean position.
  noise:
    # spread (from the points' spread and effective count) or fixed.
    model: spread
    # fixed: sigma of each axis, m [0.0001, 10].
    fixed_sigma_m: 0.05
    # spread: lower bound of sigma, m [0.0001, 10].
    floor_sigma_m: 0.01
    # spread: expected spread of one point about the UAV's centre, m [0.0001, 10].
    point_sigma_m: 0.12
    # spread: weight of point_sigma against the observed spread, points [0, 10000].
    prior_points: 3.0
  # Process noise: spectral densities of white accelerations [0, 10000].
  process_noise:
    accel: 2.0           # horizontal (KF) or along-track (EKF), m^2/s^3
    yaw_accel: 1.0       # yaw (EKF), rad^2/s^5
    vertical_accel: 2.0  # vertical, m^2/s^3
  # One-sigma uncertainty of a new track.
  initial:
    position_m: 0.1        # m [0.0001, 100]
    velocity_mps: 3.0      # m/s [0.0001, 100]
    yaw_rad: 3.14159       # rad [0.0001, 10]
    yaw_rate_radps: 1.0    # rad/s [0.0001, 100]
  # Adaptation of the window lengths to distance and speed.
  window_policy:
    # Points on the UAV in one scan at 4 m [0.01, 1000000].
    points_at_4m: 40.0
    # The longest window must still hold this many points at the largest distance [1, 10000].
    min_points: 4.0
    # Largest dimension of the UAV, m [0.05, 5].
    uav_size_m: 0.4
    # Motion over a window at most this fraction of the UAV's size [0.01, 100].
    max_blur_fraction: 0.5
    # Shorten the window for a fast UAV: true or false (false: distance only).
    speed_term: true

# How a track starts, and the bounds of commands.
track:
  # command: wait for a start command on lcm.command_channel; position: start at start_position
  # (and again after the track is lost or reset). detect is not available yet.
  init_mode: command
  # Where the track starts with init_mode position: [x, y, z] in the sensor frame, m; ~: none.
  start_position: ~
  # Velocity the track starts with: [vx, vy, vz], m/s.
  start_velocity: [0.0, 0.0, 0.0]
  # Commands (and start_position) are refused beyond these bounds per axis:
  max_abs_position_m: 500.0   # m [1, 10000]
  max_abs_velocity_mps: 50.0  # m/s [0.1, 1000]

# LCM: where the state, status and commands go.
lcm:
  # LCM URL. ttl=0 keeps the multicast on this host; ttl=1 reaches the local network.
  url: udpm://239.255.76.67:7667?ttl=0
  # Channels (1 to 63 of A-Z a-z 0-9 _ - . /, all different).
  state_channel: UAVTRACK_STATE      # uavtrack.track_state_t, every scan
  status_channel: UAVTRACK_STATUS    # uavtrack.tracker_status_t, every status_period_s
  command_channel: UAVTRACK_CMD      # uavtrack.track_command_t, received
  # Period of the status report, s [0.1, 60].
  status_period_s: 1.0

log:
  # trace, debug, info, warn, error, critical or off (--log-level overrides it).
  level: info
