# The recorded-data sources: sans-IO container parsers on bytes made here, and bags written by
# Debian's python3-rosbag (run with Debian's interpreter, which sees python3-rosbag).
set(UAVTRACK_DEBIAN_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python that imports Debian's python3-rosbag (YOLO and bag tests)")
foreach(unit recording_kind bag_records bag_reader chunk_codec ros_message_definition
             ros_point_messages lvx_reader)
  uavtrack_add_test(recording_${unit} test_${unit}.cpp LIBS uavtrack_recording)
endforeach()
foreach(unit bag_recording recording_info)
  uavtrack_add_test(recording_${unit} test_${unit}.cpp LIBS uavtrack_recording
                                                           uavtrack_synthetic_capture)
  target_compile_definitions(recording_${unit} PRIVATE
    UAVTRACK_DEBIAN_PYTHON="${UAVTRACK_DEBIAN_PYTHON}"
    UAVTRACK_TEST_BAG_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/write_test_bags.py")
endforeach()
