# The daemon's configuration: the YAML file, its command-line overrides, logging setup.
include(GNUInstallDirs)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)

add_library(uavtrack_config STATIC daemon_config.cpp lcm_url.cpp log_throttle.cpp logging.cpp
                                   memory_policy.cpp)
target_include_directories(uavtrack_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_config PUBLIC uavtrack_core uavtrack_detect uavtrack_driver_codec Eigen3::Eigen
                                             spdlog::spdlog PRIVATE yaml-cpp)
uavtrack_warnings(uavtrack_config)

# Loads the OpenCV module (detect/CMakeLists.txt), which the YOLO detector and the detect
# command's pictures need; built before whatever links this.
add_library(uavtrack_opencv_loader STATIC opencv_module_loader.cpp)
target_include_directories(uavtrack_opencv_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_opencv_loader PUBLIC uavtrack_detect PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(uavtrack_opencv_loader PRIVATE
  UAVTRACK_VERSION="${PROJECT_VERSION}"
  UAVTRACK_INSTALLED_MODULE_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/uavtrack")
add_dependencies(uavtrack_opencv_loader uavtrack_opencv)
uavtrack_warnings(uavtrack_opencv_loader)
target_link_libraries(uavtrack_config PUBLIC uavtrack_opencv_loader)

add_library(uavtrack_config_cli STATIC config_cli.cpp command_config.cpp json_output.cpp)
target_link_libraries(uavtrack_config_cli PUBLIC uavtrack_config CLI11::CLI11)
target_compile_definitions(uavtrack_config_cli PRIVATE
  UAVTRACK_DEFAULT_CONFIG="${CMAKE_INSTALL_FULL_SYSCONFDIR}/uavtrack/uavtrack.yaml")
uavtrack_warnings(uavtrack_config_cli)
