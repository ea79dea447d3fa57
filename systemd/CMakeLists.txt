# The service unit and the snippets that make its user and state folder, installed where systemd
# looks for packaged units. The unit names /usr/bin and /etc; an install elsewhere gets a copy
# pointing at the install prefix.
include(GNUInstallDirs)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/uavtrack.service unit)
string(REPLACE "/usr/bin/uavtrack" "${CMAKE_INSTALL_FULL_BINDIR}/uavtrack" unit "${unit}")
string(REPLACE "/etc/uavtrack/" "${CMAKE_INSTALL_FULL_SYSCONFDIR}/uavtrack/" unit "${unit}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/uavtrack.service CONTENT "${unit}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS uavtrack.service)

install(FILES ${CMAKE_CURRENT_BINARY_DIR}/uavtrack.service
        DESTINATION lib/systemd/system)
install(FILES uavtrack.sysusers DESTINATION lib/sysusers.d RENAME uavtrack.conf)
install(FILES uavtrack.tmpfiles DESTINATION lib/tmpfiles.d RENAME uavtrack.conf)
# The drop-in that lets the LiDAR's network through the unit's IP address filter, to copy into
# /etc/systemd/system/uavtrack.service.d/ (README.md, "On the vehicle").
install(FILES lidar-network.conf DESTINATION ${CMAKE_INSTALL_DOCDIR})
