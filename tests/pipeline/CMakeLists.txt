uavtrack_add_test(pipeline_datagram_decoder test_datagram_decoder.cpp LIBS uavtrack_pipeline)
uavtrack_add_test(pipeline_packet_timeline test_packet_timeline.cpp LIBS uavtrack_pipeline)
uavtrack_add_test(pipeline_tum_reader test_tum_reader.cpp LIBS uavtrack_pipeline)
uavtrack_add_test(pipeline_detection_worker test_detection_worker.cpp LIBS uavtrack_pipeline)
uavtrack_add_test(pipeline_block_ring test_block_ring.cpp LIBS uavtrack_pipeline)
uavtrack_add_test(pipeline_tracking_pipeline test_tracking_pipeline.cpp
                  LIBS uavtrack_pipeline uavtrack_synthetic_capture)
uavtrack_add_test(pipeline_replay test_replay.cpp LIBS uavtrack_pipeline uavtrack_synthetic_capture)
uavtrack_add_test(pipeline_tcpdump_capture test_tcpdump_capture.cpp
                  LIBS uavtrack_pipeline uavtrack_synthetic_capture)
# pcap, .lvx and python3-rosbag's bags of one track (Debian's interpreter sees python3-rosbag).
uavtrack_add_test(pipeline_replay_recordings test_replay_recordings.cpp
                  LIBS uavtrack_pipeline uavtrack_synthetic_capture uavtrack_pcap)
target_compile_definitions(pipeline_replay_recordings PRIVATE
  UAVTRACK_DEBIAN_PYTHON="${UAVTRACK_DEBIAN_PYTHON}"
  UAVTRACK_PCAP_TO_BAG_SCRIPT="${CMAKE_SOURCE_DIR}/tests/recording/pcap_to_custom_bag.py")
uavtrack_add_test(pipeline_detection_stage test_detection_stage.cpp
                  LIBS uavtrack_pipeline uavtrack_synthetic_capture)
