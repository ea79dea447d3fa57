# libFuzzer targets for the Livox SDK v1 decoders. Built only with clang and UAVTRACK_FUZZ=ON.
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DUAVTRACK_FUZZ=ON
#   cmake --build build-fuzz --target uavtrack_fuzz_control_frame uavtrack_fuzz_data_packet
#   build-fuzz/fuzz/driver/uavtrack_fuzz_control_frame -max_total_time=60
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "fuzz/driver: libFuzzer needs clang; fuzz targets skipped")
  return()
endif()


# The codec again, instrumented for coverage and the sanitizers.
get_target_property(_codec_sources uavtrack_driver_codec SOURCES)
get_target_property(_codec_dir uavtrack_driver_codec SOURCE_DIR)
list(TRANSFORM _codec_sources PREPEND "${_codec_dir}/")
add_library(uavtrack_driver_codec_fuzz STATIC ${_codec_sources})
target_include_directories(uavtrack_driver_codec_fuzz PUBLIC ${_codec_dir}/include)
target_link_libraries(uavtrack_driver_codec_fuzz PUBLIC uavtrack_core Boost::headers)
target_compile_options(uavtrack_driver_codec_fuzz
  PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
uavtrack_warnings(uavtrack_driver_codec_fuzz)

foreach(_name control_frame data_packet)
  add_executable(uavtrack_fuzz_${_name} fuzz_${_name}.cpp)
  target_link_libraries(uavtrack_fuzz_${_name} PRIVATE uavtrack_driver_codec_fuzz)
  target_compile_options(uavtrack_fuzz_${_name} PRIVATE ${_fuzz_flags})
  target_link_options(uavtrack_fuzz_${_name} PRIVATE ${_fuzz_flags})
  uavtrack_warnings(uavtrack_fuzz_${_name})
endforeach()
