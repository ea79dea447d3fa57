# `uavtrack replay`: the command over pipeline/'s replay engine.
add_library(uavtrack_replay_command STATIC replay_command.cpp)
target_include_directories(uavtrack_replay_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_replay_command PUBLIC CLI11::CLI11
  PRIVATE uavtrack_pipeline uavtrack_config_cli uavtrack_lcm)
uavtrack_warnings(uavtrack_replay_command)
