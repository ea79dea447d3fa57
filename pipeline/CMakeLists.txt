# The live and replay path below every command: decode, ring, scan assembly, tracker thread,
# state sinks, and the replay engine that replay, detect and eval share. It includes and links
# nothing of daemon/, tools/ or bench/.
find_package(Threads REQUIRED)
add_library(uavtrack_pipeline STATIC
  bag_state_writer.cpp
  capture_scans.cpp
  datagram_decoder.cpp
  packet_timeline.cpp
  detection_stage.cpp
  detection_timing.cpp
  detection_worker.cpp
  recorded_points.cpp
  replay.cpp
  status_timeline.cpp
  tracking_pipeline.cpp
  trajectory_files.cpp
  tum_reader.cpp
)
target_include_directories(uavtrack_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_pipeline PUBLIC uavtrack_core uavtrack_detect uavtrack_driver_codec
                                               uavtrack_recording uavtrack_pcap
                                               Threads::Threads)
uavtrack_warnings(uavtrack_pipeline)

add_subdirectory(config)
add_subdirectory(lcm)
add_subdirectory(live)
