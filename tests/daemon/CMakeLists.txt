# The real `uavtrack` program as child processes: the tests need its path and a fresh build of it.
foreach(name daemon_lcm daemon_reconnect)
  uavtrack_add_test(${name} test_${name}.cpp SERIAL
                    LIBS uavtrack_lcm uavtrack_pipeline uavtrack_synthetic_capture)
  target_compile_definitions(${name} PRIVATE UAVTRACK_BINARY="$<TARGET_FILE:uavtrack>")
  add_dependencies(${name} uavtrack)
endforeach()

# Untrusted input, end to end: forged and corrupted timestamps, spoofed broadcasts and foreign
# senders, honest counters, signals, a full disk under `record`, configurations `run` refuses.
foreach(name daemon_timestamps daemon_spoofing daemon_counters daemon_signals record_full_disk
             daemon_check_config)
  uavtrack_add_test(${name} test_${name}.cpp SERIAL
                    LIBS uavtrack_lcm uavtrack_pipeline uavtrack_synthetic_capture uavtrack_service)
  target_compile_definitions(${name} PRIVATE UAVTRACK_BINARY="$<TARGET_FILE:uavtrack>")
  add_dependencies(${name} uavtrack)
endforeach()

# The bundled captures' replayed states, pinned by hash.
uavtrack_add_test(replay_pinned_states test_replay_pinned_states.cpp)
target_compile_definitions(replay_pinned_states PRIVATE UAVTRACK_BINARY="$<TARGET_FILE:uavtrack>"
                                                        UAVTRACK_SAMPLES="${PROJECT_SOURCE_DIR}/pcap_samples")
add_dependencies(replay_pinned_states uavtrack)

# README.md's quick start: emulate, run and watch with their defaults.
uavtrack_add_test(daemon_first_run test_daemon_first_run.cpp SERIAL)
target_compile_definitions(daemon_first_run PRIVATE UAVTRACK_BINARY="$<TARGET_FILE:uavtrack>"
                                                    UAVTRACK_CONFIG="${PROJECT_SOURCE_DIR}/config/uavtrack.yaml")
add_dependencies(daemon_first_run uavtrack)

# The shipped program against the benchmarks' own.
uavtrack_add_test(shipped_binary test_shipped_binary.cpp)
target_compile_definitions(shipped_binary PRIVATE UAVTRACK_BINARY="$<TARGET_FILE:uavtrack>"
                                                  UAVTRACK_BENCH_BINARY="$<TARGET_FILE:uavtrack-bench>"
                                                  UAVTRACK_VERSION="${PROJECT_VERSION}")
add_dependencies(shipped_binary uavtrack uavtrack-bench)

# The options every command that reads the configuration shares.
uavtrack_add_test(shared_options test_shared_options.cpp)
target_compile_definitions(shared_options PRIVATE UAVTRACK_BINARY="$<TARGET_FILE:uavtrack>"
                                                  UAVTRACK_BENCH_BINARY="$<TARGET_FILE:uavtrack-bench>"
                                                  UAVTRACK_SAMPLES="${PROJECT_SOURCE_DIR}/pcap_samples")
add_dependencies(shared_options uavtrack uavtrack-bench)
