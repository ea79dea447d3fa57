# `uavtrack detect`: the detector on captures, PNG range images, the detection figures on the
# simulator's suite.
add_library(uavtrack_detect_command STATIC
  detect_command.cpp
  detect_images.cpp
  detect_suite.cpp
  png_file.cpp
  track_info.cpp
)
target_include_directories(uavtrack_detect_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_detect_command
  PUBLIC uavtrack_detect CLI11::CLI11
  PRIVATE uavtrack_pipeline uavtrack_config_cli uavtrack_opencv_loader uavtrack_pcap PNG::PNG)
uavtrack_warnings(uavtrack_detect_command)
