# `uavtrack record`: the connected device's datagrams into pcap files.
add_library(uavtrack_record_command STATIC device_options.cpp record_command.cpp)
target_include_directories(uavtrack_record_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_record_command PUBLIC CLI11::CLI11 PRIVATE uavtrack_live)
uavtrack_warnings(uavtrack_record_command)
