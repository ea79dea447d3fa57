# The default configuration, installed where the daemon looks for it (CMAKE_INSTALL_FULL_SYSCONFDIR):
# /etc for the /usr prefix of a package, PREFIX/etc otherwise.
include(GNUInstallDirs)
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(config_destination ${CMAKE_INSTALL_FULL_SYSCONFDIR}/uavtrack)
else()
  set(config_destination ${CMAKE_INSTALL_SYSCONFDIR}/uavtrack)
endif()
install(FILES uavtrack.yaml DESTINATION ${config_destination})
