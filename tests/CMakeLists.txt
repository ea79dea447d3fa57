find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(uavtrack_catch_main STATIC catch_main.cpp)
target_link_libraries(uavtrack_catch_main PUBLIC Catch2::Catch2)

# uavtrack_add_test(NAME source.cpp LIBS lib...): one test executable per unit under test.
# SERIAL: the test runs no other test beside it (real processes streaming in real time, whose
# timing a second test on a 2-core machine would disturb).
function(uavtrack_add_test name source)
  cmake_parse_arguments(ARG "SERIAL" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE uavtrack_catch_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  uavtrack_warnings(${name})
  # A test name that does not match itself as a filter (a ';' in it) fails instead of running
  # nothing and passing. (This Catch2 takes one --warn; NoAssertions is checked by running the
  # executables with --warn NoAssertions.)
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  # The OpenCV module is found in the build tree (tests live deeper than the executables).
  catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests
                       PROPERTIES RUN_SERIAL ${serial}
                       ENVIRONMENT "UAVTRACK_MODULE_DIR=${PROJECT_BINARY_DIR}/lib/uavtrack")
endfunction()

add_subdirectory(core)
add_subdirectory(driver)
add_subdirectory(pcap)
add_subdirectory(recording)
add_subdirectory(pipeline)
add_subdirectory(live)
add_subdirectory(lcm)
add_subdirectory(config)
add_subdirectory(eval)
add_subdirectory(horizon)
add_subdirectory(tracking)
add_subdirectory(detect)
add_subdirectory(daemon)
add_subdirectory(watch)
add_subdirectory(bench)
