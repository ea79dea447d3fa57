add_library(uavtrack_run STATIC daemon_signals.cpp run_command.cpp status_loop.cpp track_commands.cpp)
target_include_directories(uavtrack_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_run PUBLIC CLI11::CLI11
  PRIVATE uavtrack_live uavtrack_lcm uavtrack_config_cli uavtrack_service)
uavtrack_warnings(uavtrack_run)
