# libFuzzer target for capture ingestion (pcap/pcapng, link layers, UDP, data packets).
# Built only with clang and UAVTRACK_FUZZ=ON, after fuzz/driver (which instruments the codec).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

get_target_property(_pcap_sources uavtrack_pcap SOURCES)
get_target_property(_pcap_dir uavtrack_pcap SOURCE_DIR)
get_target_property(_pcap_definitions uavtrack_pcap COMPILE_DEFINITIONS)  # libpcap's soname
list(TRANSFORM _pcap_sources PREPEND "${_pcap_dir}/")
add_executable(uavtrack_fuzz_capture fuzz_capture.cpp ${_pcap_sources}
               ${PROJECT_SOURCE_DIR}/pipeline/datagram_decoder.cpp
               ${PROJECT_SOURCE_DIR}/pipeline/packet_timeline.cpp)
target_include_directories(uavtrack_fuzz_capture PRIVATE ${_pcap_dir}/include
                           ${PROJECT_SOURCE_DIR}/pipeline)
target_compile_definitions(uavtrack_fuzz_capture PRIVATE ${_pcap_definitions})
target_link_libraries(uavtrack_fuzz_capture PRIVATE uavtrack_driver_codec_fuzz uavtrack_on_demand
                      PkgConfig::PCAP)
target_compile_options(uavtrack_fuzz_capture PRIVATE ${_fuzz_flags})
target_link_options(uavtrack_fuzz_capture PRIVATE ${_fuzz_flags})
uavtrack_warnings(uavtrack_fuzz_capture)
