
add_executable(uavtrack main.cpp discover.cpp emulate.cpp)
target_link_libraries(uavtrack PRIVATE uavtrack_replay uavtrack_run uavtrack_live uavtrack_sim_command uavtrack_eval_command
                                       uavtrack_detect_command uavtrack_info_command
                                       uavtrack_emulator uavtrack_horizon_feed CLI11::CLI11)
uavtrack_warnings(uavtrack)
install(TARGETS uavtrack RUNTIME DESTINATION bin)
