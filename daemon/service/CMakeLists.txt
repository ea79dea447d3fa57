# The service manager's side: sd_notify readiness, status and watchdog, through libsystemd opened
# on first use (only its header is needed to build).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
uavtrack_library_soname(UAVTRACK_LIBSYSTEMD_SONAME SYSTEMD systemd)
add_library(uavtrack_service STATIC systemd_notify.cpp udp_sockets.cpp)
target_include_directories(uavtrack_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(uavtrack_service PRIVATE ${SYSTEMD_INCLUDE_DIRS})
target_compile_definitions(uavtrack_service PRIVATE
                           UAVTRACK_LIBSYSTEMD_SONAME="${UAVTRACK_LIBSYSTEMD_SONAME}")
target_link_libraries(uavtrack_service PRIVATE uavtrack_on_demand)
uavtrack_warnings(uavtrack_service)
