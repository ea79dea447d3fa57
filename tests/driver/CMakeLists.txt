# Tests of the Livox SDK v1 driver: one executable per unit under test, plus the session against
# the emulator over loopback UDP.
set(_codec uavtrack_driver_codec)
foreach(unit result byte_io crc control_frame commands status_code timestamp packet_layout
             data_packet)
  uavtrack_add_test(driver_${unit}_test test_${unit}.cpp LIBS ${_codec})
endforeach()
uavtrack_add_test(driver_decode_bench_test test_decode_bench.cpp LIBS uavtrack_driver_bench)
uavtrack_add_test(driver_datagram_batch_test test_datagram_batch.cpp LIBS uavtrack_driver)
uavtrack_add_test(driver_datagram_reader_test test_datagram_reader.cpp LIBS uavtrack_driver)
uavtrack_add_test(driver_session_logic_test test_session_logic.cpp LIBS uavtrack_driver)
uavtrack_add_test(driver_emulator_logic_test test_emulator_logic.cpp LIBS uavtrack_emulator)
uavtrack_add_test(driver_session_emulator_test test_session_emulator.cpp LIBS uavtrack_emulator)
uavtrack_add_test(driver_on_demand_library_test test_on_demand_library.cpp LIBS uavtrack_on_demand)
