foreach(unit hard_suite tracker_mechanisms)
  uavtrack_add_test(tracking_${unit} test_${unit}.cpp LIBS uavtrack_core uavtrack_horizon_sim)
  target_compile_definitions(tracking_${unit} PRIVATE
    UAVTRACK_HARD_SUITE="${PROJECT_SOURCE_DIR}/tools/sim/hard.yaml")
endforeach()
