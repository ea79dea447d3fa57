# LCM: the state, status and command messages of the daemon, their publishers and the listener.
find_package(Threads REQUIRED)
add_library(uavtrack_lcm STATIC
  command_decoder.cpp
  command_parser.cpp
  lcm_command_listener.cpp
  lcm_publishers.cpp
  state_message.cpp
  status_message.cpp
)
target_include_directories(uavtrack_lcm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_lcm PUBLIC uavtrack_lcmtypes uavtrack_pipeline uavtrack_config uavtrack_driver
                                          Eigen3::Eigen Threads::Threads)
uavtrack_warnings(uavtrack_lcm)
