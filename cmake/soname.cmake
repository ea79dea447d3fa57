# The sonames of system libraries the build opens on demand (driver/on_demand), read off the
# libraries pkg-config found.

# uavtrack_soname(<var> <library file>): the SONAME recorded in a shared library, the name the
# dynamic loader opens (Debian's libpcap 1.10 is libpcap.so.0.8, upstream's libpcap.so.1).
function(uavtrack_soname var file)
  execute_process(COMMAND ${CMAKE_OBJDUMP} -p "${file}" OUTPUT_VARIABLE dump
                  RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0 OR NOT dump MATCHES "SONAME[ \t]+([^ \t\r\n]+)")
    message(FATAL_ERROR "no SONAME read from ${file} by ${CMAKE_OBJDUMP} -p")
  endif()
  set(${var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

# uavtrack_library_soname(<var> <pkg-config prefix> <library name>): the SONAME of the library
# pkg_check_modules(<prefix> ...) found, e.g. (PCAP_SONAME PCAP pcap).
function(uavtrack_library_soname var prefix name)
  foreach(file IN LISTS ${prefix}_LINK_LIBRARIES)
    if(file MATCHES "/lib${name}\\.so")
      uavtrack_soname(soname "${file}")
      set(${var} "${soname}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "lib${name}.so is not among ${prefix}_LINK_LIBRARIES: ${${prefix}_LINK_LIBRARIES}")
endfunction()
