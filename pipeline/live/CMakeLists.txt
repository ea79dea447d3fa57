# Live ingest: the device session's datagrams into the pipeline.
add_library(uavtrack_live STATIC live_ingest.cpp read_pacer.cpp)
target_include_directories(uavtrack_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_live PUBLIC uavtrack_pipeline uavtrack_driver uavtrack_pcap)
uavtrack_warnings(uavtrack_live)
