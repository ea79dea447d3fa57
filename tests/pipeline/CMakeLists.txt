uavtrack_add_test(pipeline_datagram_decoder test_datagram_decoder.cpp LIBS uavtrack_pipeline)
uavtrack_add_test(pipeline_tum_reader test_tum_reader.cpp LIBS uavtrack_pipeline)
uavtrack_add_test(pipeline_tracking_pipeline test_tracking_pipeline.cpp
                  LIBS uavtrack_pipeline uavtrack_synthetic_capture)
uavtrack_add_test(pipeline_replay test_replay.cpp LIBS uavtrack_replay uavtrack_synthetic_capture)
uavtrack_add_test(pipeline_tcpdump_capture test_tcpdump_capture.cpp
                  LIBS uavtrack_replay uavtrack_synthetic_capture)
