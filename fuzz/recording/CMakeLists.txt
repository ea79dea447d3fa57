# libFuzzer target for the recording parsers (ROS 1 bags, .lvx). Built only with clang and
# UAVTRACK_FUZZ=ON, after fuzz/driver (which instruments the codec).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

find_package(BZip2 REQUIRED)
get_target_property(_recording_sources uavtrack_recording SOURCES)
get_target_property(_recording_dir uavtrack_recording SOURCE_DIR)
list(TRANSFORM _recording_sources PREPEND "${_recording_dir}/")
add_executable(uavtrack_fuzz_recording fuzz_recording.cpp ${_recording_sources})
target_include_directories(uavtrack_fuzz_recording PRIVATE ${_recording_dir}/include)
target_link_libraries(uavtrack_fuzz_recording PRIVATE uavtrack_driver_codec_fuzz uavtrack_pcap
                                                      BZip2::BZip2 PkgConfig::LZ4 Eigen3::Eigen)
target_compile_options(uavtrack_fuzz_recording PRIVATE ${_fuzz_flags})
target_link_options(uavtrack_fuzz_recording PRIVATE ${_fuzz_flags})
uavtrack_warnings(uavtrack_fuzz_recording)
