find_package(CLI11 REQUIRED)

add_executable(uavtrack main.cpp $<TARGET_OBJECTS:uavtrack_alloc_counter>)
target_link_libraries(uavtrack PRIVATE uavtrack_bench CLI11::CLI11)
uavtrack_warnings(uavtrack)
install(TARGETS uavtrack RUNTIME DESTINATION bin)
