# `uavtrack watch`: the daemon's LCM states and status as one line per second.
add_library(uavtrack_watch_command STATIC watch_command.cpp watch_view.cpp)
target_include_directories(uavtrack_watch_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_watch_command PUBLIC uavtrack_lcmtypes CLI11::CLI11
                                             PRIVATE uavtrack_config_cli)
uavtrack_warnings(uavtrack_watch_command)
