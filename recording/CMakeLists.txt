# Recorded data of every kind behind one source: pcap/pcapng captures, ROS 1 bags (our own
# streaming reader of format 2.0, chunks through libbz2 and liblz4) and Livox Viewer .lvx files.
# The container parsers read from a ByteStream, so the tests feed them bytes they made.
find_package(BZip2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET GLOBAL liblz4)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(uavtrack_recording STATIC
  src/bag_poses.cpp
  src/bag_reader.cpp
  src/bag_recording.cpp
  src/bag_writer.cpp
  src/bag_records.cpp
  src/byte_stream.cpp
  src/chunk_codec.cpp
  src/lvx_reader.cpp
  src/lvx_recording.cpp
  src/open_recording.cpp
  src/pcap_recording.cpp
  src/recording_info.cpp
  src/recording_kind.cpp
  src/ros_message_encoding.cpp
  src/ros_message_definition.cpp
  src/ros_message_value.cpp
  src/ros_point_messages.cpp
  src/ros_pose_messages.cpp
)
target_include_directories(uavtrack_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uavtrack_recording PUBLIC uavtrack_core uavtrack_driver_codec uavtrack_pcap
                                                Eigen3::Eigen
                                         PRIVATE BZip2::BZip2 PkgConfig::LZ4)
uavtrack_warnings(uavtrack_recording)
