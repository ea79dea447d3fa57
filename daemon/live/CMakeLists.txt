# The live path: device session into the tracking pipeline and the recorder.
add_library(uavtrack_live STATIC device_options.cpp live_ingest.cpp record_command.cpp)
target_include_directories(uavtrack_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_live PUBLIC uavtrack_pipeline uavtrack_driver uavtrack_pcap CLI11::CLI11)
uavtrack_warnings(uavtrack_live)
