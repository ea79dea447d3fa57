# System libraries opened on first use (dlopen), so that the process start does not map them.
add_library(uavtrack_on_demand STATIC src/on_demand_library.cpp)
target_include_directories(uavtrack_on_demand PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uavtrack_on_demand PUBLIC ${CMAKE_DL_LIBS})
target_compile_features(uavtrack_on_demand PUBLIC cxx_std_20)
uavtrack_warnings(uavtrack_on_demand)
