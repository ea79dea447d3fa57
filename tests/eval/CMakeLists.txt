uavtrack_add_test(eval_methods test_eval_methods.cpp LIBS uavtrack_eval)
uavtrack_add_test(eval_tables test_eval_tables.cpp LIBS uavtrack_eval)
uavtrack_add_test(eval_json test_eval_json.cpp LIBS uavtrack_eval)
uavtrack_add_test(eval_findings test_eval_findings.cpp LIBS uavtrack_eval)
uavtrack_add_test(eval_capture test_eval_capture.cpp LIBS uavtrack_eval uavtrack_synthetic_capture)
uavtrack_add_test(eval_end_to_end test_eval_end_to_end.cpp
                  LIBS uavtrack_eval uavtrack_synthetic_capture)
uavtrack_add_test(eval_recordings test_eval_recordings.cpp
                  LIBS uavtrack_eval uavtrack_synthetic_capture)
target_compile_definitions(eval_recordings PRIVATE
  UAVTRACK_DEBIAN_PYTHON="${UAVTRACK_DEBIAN_PYTHON}"
  UAVTRACK_PCAP_TO_BAG_SCRIPT="${CMAKE_SOURCE_DIR}/tests/recording/pcap_to_custom_bag.py")
