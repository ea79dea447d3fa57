uavtrack_add_test(config_daemon_config test_daemon_config.cpp LIBS uavtrack_config uavtrack_config_cli)
target_compile_definitions(config_daemon_config PRIVATE
  UAVTRACK_SHIPPED_CONFIG="${PROJECT_SOURCE_DIR}/config/uavtrack.yaml")
target_link_libraries(config_daemon_config PRIVATE yaml-cpp)

uavtrack_add_test(config_logging test_logging.cpp LIBS uavtrack_config)

uavtrack_add_test(service_systemd_notify test_systemd_notify.cpp LIBS uavtrack_service)

uavtrack_add_test(service_unit_security test_unit_security.cpp)
target_compile_definitions(service_unit_security PRIVATE
  UAVTRACK_UNIT_FILE="${PROJECT_SOURCE_DIR}/systemd/uavtrack.service"
  UAVTRACK_SYSUSERS_FILE="${PROJECT_SOURCE_DIR}/systemd/uavtrack.sysusers")

uavtrack_add_test(config_lcm_url test_lcm_url.cpp LIBS uavtrack_config)
uavtrack_add_test(config_log_throttle test_log_throttle.cpp LIBS uavtrack_config)
uavtrack_add_test(service_udp_sockets test_udp_sockets.cpp LIBS uavtrack_service)
uavtrack_add_test(config_json_output test_json_output.cpp LIBS uavtrack_config_cli)

uavtrack_add_test(config_opencv_module_loader test_opencv_module_loader.cpp
                  LIBS uavtrack_opencv_loader)
target_compile_definitions(config_opencv_module_loader PRIVATE
                           UAVTRACK_VERSION="${PROJECT_VERSION}")

uavtrack_add_test(config_memory_policy test_memory_policy.cpp LIBS uavtrack_config)
