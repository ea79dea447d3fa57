# The service manager's side: sd_notify readiness, status and watchdog.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(uavtrack_service STATIC systemd_notify.cpp udp_sockets.cpp)
target_include_directories(uavtrack_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uavtrack_service PUBLIC PkgConfig::SYSTEMD)
uavtrack_warnings(uavtrack_service)
