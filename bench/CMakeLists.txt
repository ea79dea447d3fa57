# Benchmarks behind `uavtrack-bench`; they print figures and never assert timings.
add_library(uavtrack_bench STATIC reference_tracker.cpp tracker_bench.cpp)
target_include_directories(uavtrack_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_bench PUBLIC uavtrack_core uavtrack_synthetic)
uavtrack_warnings(uavtrack_bench)

# Replaces the global operator new to count allocations: linked into the program only.
add_library(uavtrack_alloc_counter OBJECT alloc_counter.cpp)
uavtrack_warnings(uavtrack_alloc_counter)

add_library(uavtrack_replay_bench STATIC replay_bench.cpp bag_replay_bench.cpp custom_msg_bag.cpp)
target_include_directories(uavtrack_replay_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_replay_bench PUBLIC uavtrack_pipeline uavtrack_synthetic_capture
                                                   uavtrack_recording PRIVATE uavtrack_config)
uavtrack_warnings(uavtrack_replay_bench)

# The detector's cost on synthetic scans and on a capture's.
add_library(uavtrack_detect_bench STATIC detect_bench.cpp)
target_include_directories(uavtrack_detect_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_detect_bench PUBLIC uavtrack_pipeline uavtrack_synthetic
                                            PRIVATE uavtrack_config_cli)
uavtrack_warnings(uavtrack_detect_bench)

add_library(uavtrack_bench_command STATIC bench_command.cpp)
target_link_libraries(uavtrack_bench_command
  PUBLIC CLI11::CLI11 PRIVATE uavtrack_bench uavtrack_replay_bench uavtrack_driver_bench
                              uavtrack_detect_bench uavtrack_config_cli)
target_include_directories(uavtrack_bench_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
uavtrack_warnings(uavtrack_bench_command)

# `uavtrack-bench pipeline`: the live path from an emulated Horizon to LCM.
add_library(uavtrack_pipeline_bench STATIC pipeline_bench.cpp)
target_include_directories(uavtrack_pipeline_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_pipeline_bench
  PUBLIC uavtrack_live uavtrack_lcm uavtrack_config uavtrack_emulator)
uavtrack_warnings(uavtrack_pipeline_bench)
target_link_libraries(uavtrack_bench_command PRIVATE uavtrack_pipeline_bench)

# The benchmarks' own program, built beside `uavtrack` (`bench bag` runs that `uavtrack replay`).
add_executable(uavtrack-bench main.cpp $<TARGET_OBJECTS:uavtrack_alloc_counter>)
target_link_libraries(uavtrack-bench PRIVATE uavtrack_bench_command uavtrack_config)
set_target_properties(uavtrack-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/daemon)
add_dependencies(uavtrack-bench uavtrack)
uavtrack_warnings(uavtrack-bench)
install(TARGETS uavtrack-bench RUNTIME DESTINATION bin)
