# uavtrack eval: the methods over captures with ground truth, tables, JSON, plots, findings.
find_package(yaml-cpp REQUIRED)
add_library(uavtrack_eval STATIC
  eval_capture.cpp
  eval_findings.cpp
  eval_json.cpp
  eval_manifest.cpp
  eval_methods.cpp
  eval_plots.cpp
  eval_progress.cpp
  eval_runner.cpp
  eval_tables.cpp
  eval_truth.cpp
)
target_include_directories(uavtrack_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_eval PUBLIC uavtrack_pipeline uavtrack_pcap
                                            uavtrack_recording PRIVATE yaml-cpp)
uavtrack_warnings(uavtrack_eval)

add_library(uavtrack_eval_command STATIC eval_command.cpp calibrate_command.cpp
                                         eval_config_file.cpp)
target_link_libraries(uavtrack_eval_command PUBLIC uavtrack_eval CLI11::CLI11
  PRIVATE uavtrack_config_cli)
uavtrack_warnings(uavtrack_eval_command)
