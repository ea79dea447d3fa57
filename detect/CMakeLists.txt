# cmake/FindOpenCV.cmake: Debian's per-module packages carry no OpenCVConfig.cmake.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)

# Range images and detectors: pure (no I/O, threads, clocks or logging).
add_library(uavtrack_detect STATIC)
target_sources(uavtrack_detect PRIVATE src/range_image.cpp)
target_sources(uavtrack_detect PRIVATE src/nearest_fill.cpp)
# The fill's row loops are written for the vectoriser, which GCC runs at -O2 with its cheapest
# cost model only; the dynamic model vectorises them.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/nearest_fill.cpp PROPERTIES COMPILE_OPTIONS
                              "-fvect-cost-model=dynamic")
endif()
target_sources(uavtrack_detect PRIVATE src/box_to_3d.cpp)
target_sources(uavtrack_detect PRIVATE src/ground_clearance.cpp)
target_sources(uavtrack_detect PRIVATE src/sparse_track.cpp)
target_sources(uavtrack_detect PRIVATE src/builtin_detector.cpp)
target_sources(uavtrack_detect PRIVATE src/yolo_config.cpp)
target_sources(uavtrack_detect PRIVATE src/yolo_letterbox.cpp)
target_sources(uavtrack_detect PRIVATE src/yolo_decode.cpp)
target_sources(uavtrack_detect PRIVATE src/yolo_detector.cpp)
target_include_directories(uavtrack_detect PUBLIC include)
target_link_libraries(uavtrack_detect PUBLIC uavtrack_core opencv_core opencv_imgproc opencv_dnn)
uavtrack_warnings(uavtrack_detect)
