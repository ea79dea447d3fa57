# uavtrack configuration: every key with its default. `uavtrack run --check-config` checks this
# file (an unknown key, a wrong type or an out-of-range value stops the daemon with the file, line,
# key and expected form); `--set KEY=VALUE` overrides one key, e.g. --set tracker.model=kf_cv.
# Keys left out keep their defaults.

# The Livox Horizon and the host's sockets (Livox SDK v1 protocol).
device:
  # Connect only to the device with this broadcast code (up to 15 letters and digits, printed on
  # the device); "": the first device heard. After the first connection the daemon stays with it.
  # On a vehicle, pin both this and device_ip: then no other sender can take the session.
  broadcast_code: ""
  # Connect only to a device at this IPv4 address; "": any address. Once connected, the daemon
  # takes commands' answers and data only from the device's address and ports, and ignores (and
  # counts) broadcasts with its code from elsewhere unless the device has gone silent.
  device_ip: ""
  # Host address announced to the device; "": the local address the host uses towards it.
  host_ip: ""
  # Where the device's broadcasts are received: address and UDP port (0-65535). 0.0.0.0 listens
  # on every interface. Linux hands a broadcast only to a socket bound to 0.0.0.0 or to the
  # broadcast address itself (e.g. 192.168.1.255), not to one bound to the interface's address.
  broadcast_bind: 0.0.0.0
  broadcast_port: 55000
  # Address of the command and data sockets; 0.0.0.0: every interface. On a vehicle, the
  # address of the interface the LiDAR is on.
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
  # Motion model: imm (interacting multiple models: straight, turning and manoeuvring modes of
  # constant turn rate and velocity with the velocity in Cartesian form, each an EKF; see imm
  # below), ekf_ctrv (the paper's EKF: constant turn rate and velocity in speed and heading, 3D) or
  # kf_cv (constant velocity).
  model: imm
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
  # No measurement for this long: the track is lost, s [0, 3600] ...
  lost_after_s: 1.0
  # ... with lifecycle expected_points, longer for a far UAV: until lost_after_points returns
  # [0.1, 1000000] were expected at its range since its last measurement (Eq. 5 with
  # window_policy.points_at_4m: 20 points are 0.2 s at 4 m, 2 s at 35 m), up to
  # max_lost_after_s, s [lost_after_s, 3600]. fixed: lost_after_s at any range.
  lifecycle: expected_points
  lost_after_points: 20.0
  max_lost_after_s: 5.0
  # How a tracker makes its measurement of the points it gathered: uav_mode (the weighted mean of
  # the UAV-sized group nearest the prediction: a kernel of half window_policy.uav_size_m plus
  # mode_margin_m, m [0, 5], moved to the nearest mode of the points) or sphere_mean (the mean of
  # every point in the search sphere, as in the paper).
  association: uav_mode
  mode_margin_m: 0.05
  # The static scene (scene below) and the ground under the track keep their points out of the
  # search: true or false. Points up to ground_margin_m (m [0, 5]) above the ground are ground.
  static_mask: true
  ground_margin_m: 0.15
  # Points this close to the track are not learnt into the static scene (a hovering UAV would
  # become background), m [0, 10]; 0: window_policy.uav_size_m.
  exclusion_radius_m: 0.0
  # A track that has settled on the background ends (and detection may start again): for
  # background_end_s (s [0, 3600]; 0: never) most (background_share [0, 1]) of its chosen points
  # lie where the static scene saw points in many time bins, or its centre is within
  # ground_margin_m of the ground.
  background_end_s: 0.3
  background_share: 0.8
  # Body-centre correction: the LiDAR sees the near side of the UAV, so the mean of its points
  # lies short of the body centre along the line of sight. The measurement is moved by
  # body_offset_m along the line of sight (m [-1, 1]; ~: body_offset_fraction [-1, 1] of
  # window_policy.uav_size_m) and by body_offset_vertical_m upwards (m [-1, 1]).
  # `uavtrack calibrate CAPTURE --truth GT.tum` fits both from a capture with ground truth.
  body_offset_m: ~
  body_offset_fraction: 0.1
  body_offset_vertical_m: 0.0
  # The static scene, learnt online and shared with the detector: voxels of voxel_m (m [0.05, 5])
  # counted once per bin_s (s [0.001, 10]) in which they hold points, forgetting with the time
  # constant memory_s (s [bin_s, 100000]); a voxel occupied in at least static_fraction (0.01, 1]
  # of the bins is static. It answers after ready_s (s [0, 10000]) of learning. The ground: the
  # lowest surface seen again and again in cells of ground_cell_m (m [0.1, 20]), looked up within
  # ground_search_m (m [0, 50]).
  scene:
    voxel_m: 0.25
    bin_s: 0.1
    memory_s: 10.0
    static_fraction: 0.3
    ready_s: 0.5
    ground_cell_m: 1.0
    ground_search_m: 1.5
  # model imm: the mean time in each mode before it switches to another (s [0.01, 10000]), the
  # white acceleration of the manoeuvring mode (m^2/s^3 [0, 100000]; the other modes use
  # process_noise) and the turn rate the straight mode still allows (rad/s [0.000001, 10]).
  imm:
    straight_s: 2.0
    turning_s: 1.0
    manoeuvring_s: 0.5
    manoeuvre_accel: 20.0
    straight_turn_sigma: 0.02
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
    # Points on the UAV in one scan at 4 m [0.01, 1000000]: 7.5 for a 0.45 m quadrotor seen by the
    # Horizon (scale it with the UAV's cross-section).
    points_at_4m: 7.5
    # The longest window must still hold this many points at the largest distance [1, 10000].
    min_points: 4.0
    # Largest dimension of the UAV, m [0.05, 5].
    uav_size_m: 0.4
    # Motion over a window at most this fraction of the UAV's size [0.01, 100].
    max_blur_fraction: 0.5
    # Shorten the window for a fast UAV: true or false (false: distance only).
    speed_term: true
    # ... but never below the scans expected to hold min_points returns at the UAV's range (Eq. 5):
    # true or false (false: the speed term alone).
    hold_min_points: true

# How a track starts, and the bounds of commands.
track:
  # command: wait for a start command on lcm.command_channel; position: start at start_position
  # (and again after the track is lost or reset); detect: start where the detector finds the UAV
  # in range images of the integrated scans (see detect below).
  init_mode: detect
  # Where the track starts with init_mode position: [x, y, z] in the sensor frame, m; ~: none.
  start_position: ~
  # Velocity the track starts with: [vx, vy, vz], m/s.
  start_velocity: [0.0, 0.0, 0.0]
  # Commands (and start_position) are refused beyond these bounds per axis:
  max_abs_position_m: 500.0   # m [1, 10000]
  max_abs_velocity_mps: 50.0  # m/s [0.1, 1000]
  # init_mode detect: detect the UAV again after the track is lost: true or false.
  reacquire: true

# Automatic initialisation (track.init_mode detect): range images of integrated scans and the
# built-in detector (foreground clusters in 3D, checked against the UAV's size, its height above
# the ground and the static scene the tracker learns, tracker.scene).
detect:
  # Scans integrated into one range image [1, 1000] (the paper: 30) ...
  integrate_scans: 30
  # ... and a detection run every this many scans while no track runs [1, 1000].
  every_scans: 10
  # A run works on a thread of its own and its answer is taken this many scans later, so that
  # the states of those scans go out on time; the start is moved on by the detected velocity.
  # 0: the run works on the tracker thread and its answer is taken at once [0, 999]; at most
  # every_scans - 1 is used.
  handoff_scans: 3
  # The range image: pixels, field of view (deg), points beyond max_range_m left out (m), and the
  # pixel's weights of normalised distance and intensity [0, 1].
  image:
    width: 1024
    height: 275
    fov_h_deg: 81.7
    fov_v_deg: 25.1
    max_range_m: 40.0
    distance_weight: 0.1
    intensity_weight: 0.9
    # Interleaved laser lines in the stream: a (0,0,0) point takes its direction from the points
    # this many places before and after it [1, 64].
    zero_neighbour_stride: 1
  # Euclidean clusters: neighbours closer than tolerance_m (m [0.01, 5]); smaller clusters than
  # min_points are dropped [1, 1000000] (the paper: 0.2 m and 50 points over 30 scans; a small,
  # dark UAV returns far fewer, hence 8).
  cluster:
    tolerance_m: 0.2
    min_points: 8
  # A cluster is the UAV when its largest extent is in [min_size_m, max_size_m], its vertical
  # extent at most max_height_m, and its lowest point min_clearance_m above the ground (m; the
  # sizes [0, 10], min_clearance_m [0, 100]).
  uav:
    min_size_m: 0.1
    max_size_m: 1.0
    max_height_m: 0.6
    min_clearance_m: 0.3
  builtin:
    # Groups made mostly of static background (tracker.scene, the static scene the tracker learns
    # online) are dropped once the scene has learnt for this long, s [0, 10000].
    background_after_s: 3.0
    # ... and the points of static voxels are left out before the image's points are grouped, so
    # that a UAV beside a wall or a pole is a group of its own: true or false.
    subtract_static: true
    # Consecutive images that must show the same candidate before a track starts [1, 100].
    confirm_images: 2
    # A cluster whose connected voxels (0.2 m, 26 neighbours) reach higher than this is part of a
    # taller object, e.g. the torso of a person too far away to be sampled densely, m
    # [uav.max_height_m, 10].
    max_group_height_m: 1.2
    # When an image holds no candidate: the points of all small groups are clustered again with
    # this wider tolerance, m (0: off, else [cluster.tolerance_m, 5]), so that a fast UAV's few
    # returns, spread along its path and broken into fragments, form one cluster; it is taken
    # when it moves at least streak_min_speed_mps (m/s [0.1, 100]) and its motion-compensated
    # size fits uav.
    streak_tolerance_m: 0.6
    streak_min_speed_mps: 3.0
    # When there is still none: a far UAV returns a point every few scans, too few for a cluster.
    # The points of the last window_s (s [0, 10]; 0: off) that belonged to groups too small to
    # judge alone (not tall, clear of the ground, nowhere the scene was seen twice while the
    # background was learnt) are searched for a straight track: at least
    # min_points [3, 10000] within tolerance_m (m [0.01, 5]) of a constant velocity of at most
    # max_speed_mps (m/s [0.1, 100]), spread over min_span_s (s [0.01, window_s]), whose
    # motion-compensated size fits uav; its place now goes through the checks above, and no
    # other remembered point may move along with it. Only the newest max_points
    # [min_points, 100000] are searched.
    sparse:
      window_s: 1.0
      min_points: 8
      tolerance_m: 0.3
      min_span_s: 0.4
      max_speed_mps: 15.0
      max_points: 256
  # The detector: builtin (needs no model) or yolo (YOLOv5 with your own ONNX model; none ships).
  detector: builtin
  # detector yolo: a YOLOv5 ONNX export with one output of 1 x N x (5 + classes). The range
  # image is letterboxed into the input (scaled to fit keeping its aspect ratio, centred, padded
  # with grey 114), scaled by 1/255; a box's score is objectness x class score. Its boxes, best
  # first, go through cluster and uav above; the first that holds a UAV-sized cluster at least
  # uav.min_clearance_m above the lowest point seen within 1.5 m of it (outside its box) starts
  # the track. A model file that is missing or not of this layout stops the daemon at start.
  yolo:
    # The ONNX file; "": none (needed when detector is yolo).
    model_path: ""
    # The input size the model was exported with, pixels (multiples of 32 in [32, 4096]).
    input_width: 640
    input_height: 640
    # 3: the grey range image is repeated into R, G and B; 1: a single-channel model.
    channels: 3
    # The model's class index of the UAV [0, 9999].
    class_id: 0
    # Boxes scoring below confidence are dropped, and NMS drops a box overlapping a better one by
    # an IoU above iou, both [0.01, 1]. The paper: 0.8 and 0.8 outdoors, 0.6 and 0.6 indoors.
    confidence: 0.8
    iou: 0.8

# LCM: where the state, status and commands go. LCM has no authentication: any process that
# reaches the multicast group can read the state and send commands.
lcm:
  # LCM URL: udpm://GROUP:PORT?ttl=N (group in 224.0.0.0/4, port 1-65535, ttl 0-255), memq://,
  # file://PATH or tcpq://HOST:PORT. ttl=0 keeps the multicast on this host (the daemon still
  # receives commands from the network); ttl=1 reaches the local network.
  url: udpm://239.255.76.67:7667?ttl=0
  # Channels (1 to 63 of A-Z a-z 0-9 _ - . /, all different).
  state_channel: UAVTRACK_STATE      # uavtrack.track_state_t, every scan
  status_channel: UAVTRACK_STATUS    # uavtrack.tracker_status_t, every status_period_s
  command_channel: UAVTRACK_CMD      # uavtrack.track_command_t, received
  # Period of the status report, s [0.1, 60].
  status_period_s: 1.0
  # Listen to commands on command_channel: true or false. false on a vehicle where the
  # configuration alone starts tracks (track.init_mode position or detect): nobody on the network
  # can then start, reset or switch the track.
  accept_commands: true

log:
  # trace, debug, info, warn, error, critical or off (--log-level overrides it).
  level: info
