# Captures: link-layer frames to UDP datagrams (sans-IO), and pcap/pcapng reading and writing
# through libpcap.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET GLOBAL libpcap)

add_library(uavtrack_pcap STATIC
  src/capture_source.cpp
  src/pcap_reader.cpp
  src/pcap_writer.cpp
  src/rotating_pcap_writer.cpp
  src/udp_frame.cpp
)
target_include_directories(uavtrack_pcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uavtrack_pcap PUBLIC uavtrack_driver_codec PRIVATE PkgConfig::PCAP)
uavtrack_warnings(uavtrack_pcap)
