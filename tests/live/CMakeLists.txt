uavtrack_add_test(live_live_vs_replay test_live_vs_replay.cpp
                  LIBS uavtrack_live uavtrack_pipeline uavtrack_emulator uavtrack_synthetic_capture)
uavtrack_add_test(live_read_pacer test_read_pacer.cpp LIBS uavtrack_live)
