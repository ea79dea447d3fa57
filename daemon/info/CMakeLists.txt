# `uavtrack info FILE`.
add_library(uavtrack_info_command STATIC info_command.cpp)
target_include_directories(uavtrack_info_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_info_command PUBLIC uavtrack_recording CLI11::CLI11)
uavtrack_warnings(uavtrack_info_command)
