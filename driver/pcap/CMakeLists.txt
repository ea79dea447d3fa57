# Captures: link-layer frames to UDP datagrams (sans-IO), and pcap/pcapng reading and writing
# through libpcap, opened on first use (only its header is needed to build).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET GLOBAL libpcap)
uavtrack_library_soname(UAVTRACK_LIBPCAP_SONAME PCAP pcap)

add_library(uavtrack_pcap STATIC
  src/capture_source.cpp
  src/libpcap_functions.cpp
  src/pcap_reader.cpp
  src/pcap_writer.cpp
  src/rotating_pcap_writer.cpp
  src/udp_frame.cpp
)
target_include_directories(uavtrack_pcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(uavtrack_pcap PRIVATE ${PCAP_INCLUDE_DIRS})
target_compile_definitions(uavtrack_pcap PRIVATE
                           UAVTRACK_LIBPCAP_SONAME="${UAVTRACK_LIBPCAP_SONAME}")
target_link_libraries(uavtrack_pcap PUBLIC uavtrack_driver_codec PRIVATE uavtrack_on_demand)
uavtrack_warnings(uavtrack_pcap)
