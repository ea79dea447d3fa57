
# The version source is written at every build, so that --version names the commit built.
set(_version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(uavtrack_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in -DOUTPUT=${_version_cpp}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${_version_cpp}
  COMMENT "uavtrack version source")
add_executable(uavtrack main.cpp discover.cpp emulate.cpp ${_version_cpp})
add_dependencies(uavtrack uavtrack_version_source)
target_include_directories(uavtrack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack PRIVATE uavtrack_replay_command uavtrack_run uavtrack_record_command uavtrack_sim_command uavtrack_eval_command
                                       uavtrack_detect_command uavtrack_info_command uavtrack_watch_command
                                       uavtrack_emulator uavtrack_horizon_feed uavtrack_config CLI11::CLI11)
uavtrack_warnings(uavtrack)
install(TARGETS uavtrack RUNTIME DESTINATION bin)
