# The Horizon simulator: scan pattern, ray casting against a scene, sensor model and trajectories
# (pure), suite files (YAML) and the writer of pcap, ground truth and track facts.
find_package(yaml-cpp REQUIRED)

add_library(uavtrack_horizon_sim STATIC
  src/geometry.cpp
  src/scan_pattern.cpp
  src/scene.cpp
  src/scene_builder.cpp
  src/sensor_model.cpp
  src/suite_yaml.cpp
  src/track_simulator.cpp
  src/track_writer.cpp
  src/trajectory.cpp
)
target_include_directories(uavtrack_horizon_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uavtrack_horizon_sim PUBLIC uavtrack_core uavtrack_driver_codec uavtrack_pcap
                                                  Eigen3::Eigen PRIVATE yaml-cpp)
uavtrack_warnings(uavtrack_horizon_sim)

# A simulated track streamed live through the emulator (a PointFeed), and the suite it streams by
# default, built in from tools/sim/emulator-demo.yaml.
set(_demo_yaml ${PROJECT_SOURCE_DIR}/tools/sim/emulator-demo.yaml)
file(READ ${_demo_yaml} UAVTRACK_DEMO_SUITE_YAML)
configure_file(src/demo_suite.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_suite.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_demo_yaml})
add_library(uavtrack_horizon_feed STATIC src/horizon_point_feed.cpp
                                         ${CMAKE_CURRENT_BINARY_DIR}/demo_suite.cpp)
target_link_libraries(uavtrack_horizon_feed PUBLIC uavtrack_horizon_sim uavtrack_emulator)
uavtrack_warnings(uavtrack_horizon_feed)
