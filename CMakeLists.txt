cmake_minimum_required(VERSION 3.25)
project(uavtrack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(UAVTRACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UAVTRACK_BUILD_TESTS "Build the Catch2 test suite" ON)
option(UAVTRACK_FUZZ "Build the libFuzzer targets (clang only)" OFF)

if(UAVTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors on our own targets (not on generated or third-party code).
function(uavtrack_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(core)
add_subdirectory(driver)
add_subdirectory(driver/pcap)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(daemon/pipeline)
add_subdirectory(daemon/replay)
add_subdirectory(daemon/live)
add_subdirectory(daemon/run)
add_subdirectory(daemon)
add_subdirectory(proto)
add_subdirectory(daemon/lcm)
add_subdirectory(daemon/config)
add_subdirectory(daemon/service)
add_subdirectory(systemd)
add_subdirectory(config)

if(UAVTRACK_FUZZ)
  set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                  -fno-omit-frame-pointer)
  add_subdirectory(fuzz/driver)
  add_subdirectory(fuzz/pcap)
endif()

if(UAVTRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/packaging.cmake)
