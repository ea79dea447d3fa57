add_library(uavtrack_core STATIC
  src/body_offset_fit.cpp
  src/config_error.cpp
  src/dual_tracker.cpp
  src/ct_cartesian.cpp
  src/ekf_ctrv.cpp
  src/gather.cpp
  src/gating.cpp
  src/imm.cpp
  src/kf_cv.cpp
  src/motion_noise.cpp
  src/scan_assembler.cpp
  src/scan_grid.cpp
  src/scan_window.cpp
  src/static_scene.cpp
  src/rigid_fit.cpp
  src/trajectory_alignment.cpp
  src/trajectory_error.cpp
  src/uav_mode.cpp
  src/weighting.cpp
  src/window_policy.cpp
)
target_include_directories(uavtrack_core PUBLIC include)
target_link_libraries(uavtrack_core PUBLIC Eigen3::Eigen Boost::headers)
uavtrack_position_independent(uavtrack_core)
uavtrack_warnings(uavtrack_core)
