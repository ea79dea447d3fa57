foreach(unit config_error scan_assembler trajectory_error scan_grid scan_window weighting gather gating kf_cv ekf_ctrv
             gaussian_filter fusion window_policy)
  uavtrack_add_test(core_${unit} test_${unit}.cpp LIBS uavtrack_core)
endforeach()
uavtrack_add_test(core_dual_tracker test_dual_tracker.cpp LIBS uavtrack_core uavtrack_synthetic)
foreach(unit rigid_fit trajectory_alignment static_scene uav_mode body_offset_fit imm)
  uavtrack_add_test(core_${unit} test_${unit}.cpp LIBS uavtrack_core)
endforeach()
