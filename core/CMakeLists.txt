add_library(uavtrack_core STATIC
  src/config_error.cpp
  src/dual_tracker.cpp
  src/ekf_ctrv.cpp
  src/gather.cpp
  src/gating.cpp
  src/kf_cv.cpp
  src/motion_noise.cpp
  src/scan_assembler.cpp
  src/scan_grid.cpp
  src/scan_window.cpp
  src/trajectory_error.cpp
  src/weighting.cpp
  src/window_policy.cpp
)
target_include_directories(uavtrack_core PUBLIC include)
target_link_libraries(uavtrack_core PUBLIC Eigen3::Eigen Boost::headers)
uavtrack_warnings(uavtrack_core)
