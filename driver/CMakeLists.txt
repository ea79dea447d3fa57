# Livox SDK v1 protocol: the sans-IO codec (no sockets, threads, clocks or logging).
add_library(uavtrack_driver_codec STATIC
  src/commands.cpp
  src/control_frame.cpp
  src/crc.cpp
  src/data_packet.cpp
  src/endpoint.cpp
  src/result.cpp
  src/status_code.cpp
  src/timestamp.cpp
)
add_library(uavtrack::driver_codec ALIAS uavtrack_driver_codec)
target_include_directories(uavtrack_driver_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uavtrack_driver_codec PUBLIC uavtrack_core Boost::headers)
target_compile_features(uavtrack_driver_codec PUBLIC cxx_std_20)
uavtrack_warnings(uavtrack_driver_codec)

# The device session over UDP (Boost.Asio): discovery, handshake, heartbeat, sampling, loss and
# reconnection; its protocol logic (SessionLogic) is sans-IO.
find_package(Threads REQUIRED)
add_library(uavtrack_driver STATIC
  src/asio_udp.cpp
  src/datagram_batch.cpp
  src/datagram_reader.cpp
  src/device_session.cpp
  src/discovery.cpp
  src/session_logic.cpp
)
add_library(uavtrack::driver ALIAS uavtrack_driver)
target_include_directories(uavtrack_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uavtrack_driver PUBLIC uavtrack_driver_codec Boost::headers Threads::Threads)
uavtrack_warnings(uavtrack_driver)

# A Horizon emulator on the same codec: sans-IO EmulatorLogic, packet feeds, faults, demo scene,
# and its Asio wrapper. The integration-test partner of the session and the demo without a device.
add_library(uavtrack_emulator STATIC
  emulator/src/capture_packet_feed.cpp
  emulator/src/demo_scene.cpp
  emulator/src/emulator.cpp
  emulator/src/emulator_logic.cpp
  emulator/src/fault_injector.cpp
  emulator/src/packet_feed.cpp
)
add_library(uavtrack::emulator ALIAS uavtrack_emulator)
target_include_directories(uavtrack_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/emulator/include)
target_link_libraries(uavtrack_emulator PUBLIC uavtrack_driver uavtrack_pcap)
uavtrack_warnings(uavtrack_emulator)

# Micro-benchmarks of the codec, called by `uavtrack-bench`.
add_library(uavtrack_driver_bench STATIC bench/src/decode_bench.cpp)
target_include_directories(uavtrack_driver_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bench/include)
target_link_libraries(uavtrack_driver_bench PUBLIC uavtrack_driver_codec)
uavtrack_warnings(uavtrack_driver_bench)

