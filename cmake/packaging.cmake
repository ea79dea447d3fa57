# A Debian package of the daemon: `cpack -G DEB` in the build folder (configure with
# -DCMAKE_INSTALL_PREFIX=/usr so that the binary's default configuration path is /etc/uavtrack).
# It installs the binary, the unit, the configuration (a conffile), the LCM types jar and the
# sysusers/tmpfiles snippets; postinst creates the service user and its state folder and leaves
# the service disabled for the administrator to enable.
include(GNUInstallDirs)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME uavtrack)
set(CPACK_PACKAGE_VENDOR "uavtrack")
set(CPACK_PACKAGE_CONTACT "uavtrack maintainers <uavtrack@localhost>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "UAV tracking with a Livox Horizon LiDAR, state broadcast over LCM")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # liblcm, libyaml-cpp, libspdlog, ...
# Opened on demand (driver/on_demand), so not among the binary's linked libraries that shlibdeps
# reads: libpcap for captures, libsystemd for the service manager's notifications.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "systemd, libpcap0.8, libsystemd0")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "liblcm-bin, liblcm-java, default-jre")

set(UAVTRACK_DEB_CONFFILE ${CMAKE_INSTALL_FULL_SYSCONFDIR}/uavtrack/uavtrack.yaml)
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/conffiles.in
               ${CMAKE_BINARY_DIR}/debian/conffiles @ONLY)
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/postinst.in
               ${CMAKE_BINARY_DIR}/debian/postinst @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/prerm.in
               ${CMAKE_BINARY_DIR}/debian/prerm @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/postrm.in
               ${CMAKE_BINARY_DIR}/debian/postrm @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_BINARY_DIR}/debian/conffiles ${CMAKE_BINARY_DIR}/debian/postinst
    ${CMAKE_BINARY_DIR}/debian/prerm ${CMAKE_BINARY_DIR}/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

include(CPack)
