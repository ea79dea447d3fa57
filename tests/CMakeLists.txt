find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(uavtrack_catch_main STATIC catch_main.cpp)
target_link_libraries(uavtrack_catch_main PUBLIC Catch2::Catch2)

# uavtrack_add_test(NAME source.cpp LIBS lib...): one test executable per unit under test.
function(uavtrack_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE uavtrack_catch_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  uavtrack_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}:")
endfunction()

add_subdirectory(core)
add_subdirectory(driver)
add_subdirectory(pcap)
add_subdirectory(pipeline)
add_subdirectory(live)
add_subdirectory(lcm)
add_subdirectory(config)
