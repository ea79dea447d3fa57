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
# On in the presets and CI, where we develop; off in a user's plain build, so that a compiler's
# false positive cannot stop a release build.
option(UAVTRACK_WERROR "Treat compiler warnings as errors" OFF)

if(UAVTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings on our own targets (not on generated or third-party code); errors with UAVTRACK_WERROR.
# GCC 12 reports a false -Wrestrict inside std::string's operator+ when optimising (GCC bug
# 105329), so the warning is left out on GCC before 13.
function(uavtrack_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra $<$<BOOL:${UAVTRACK_WERROR}>:-Werror>
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
endfunction()

# A static library that the OpenCV module (detect/) links as well as the executables: built as
# position-independent code, without semantic interposition, so that the executables' code from it
# is compiled as it would be without -fPIC.
function(uavtrack_position_independent target)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)

include(cmake/soname.cmake)

# Bottom up: each folder includes and links only those above it in this list.
add_subdirectory(core)
add_subdirectory(detect)
add_subdirectory(driver)
add_subdirectory(driver/on_demand)
add_subdirectory(driver/pcap)
add_subdirectory(recording)
add_subdirectory(proto)
add_subdirectory(pipeline)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(daemon/service)
add_subdirectory(daemon/replay)
add_subdirectory(daemon/detect)
add_subdirectory(daemon/info)
add_subdirectory(daemon/record)
add_subdirectory(daemon/run)
add_subdirectory(daemon/watch)
add_subdirectory(daemon)
add_subdirectory(systemd)
add_subdirectory(config)

if(UAVTRACK_FUZZ)
  set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                  -fno-omit-frame-pointer)
  add_subdirectory(fuzz/driver)
  add_subdirectory(fuzz/pcap)
  add_subdirectory(fuzz/lcm)
  add_subdirectory(fuzz/recording)
endif()

if(UAVTRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/packaging.cmake)
