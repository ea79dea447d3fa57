# libFuzzer target for the LCM command decoder (bytes from any host on the multicast group).
# Built only with clang and UAVTRACK_FUZZ=ON.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

add_executable(uavtrack_fuzz_command fuzz_command.cpp
               ${PROJECT_SOURCE_DIR}/pipeline/lcm/command_decoder.cpp)
target_include_directories(uavtrack_fuzz_command PRIVATE ${PROJECT_SOURCE_DIR}/pipeline/lcm)
target_link_libraries(uavtrack_fuzz_command PRIVATE uavtrack_lcmtypes)
target_compile_options(uavtrack_fuzz_command PRIVATE ${_fuzz_flags})
target_link_options(uavtrack_fuzz_command PRIVATE ${_fuzz_flags})
uavtrack_warnings(uavtrack_fuzz_command)
