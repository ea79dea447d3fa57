add_library(uavtrack_replay STATIC replay.cpp replay_command.cpp)
target_include_directories(uavtrack_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_replay PUBLIC uavtrack_pipeline uavtrack_pcap uavtrack_recording CLI11::CLI11
  PRIVATE uavtrack_config_cli uavtrack_lcm)
uavtrack_warnings(uavtrack_replay)
