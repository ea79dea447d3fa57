# cmake/FindOpenCV.cmake: Debian's per-module packages carry no OpenCVConfig.cmake.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
include(GNUInstallDirs)

# Range images and detectors: pure (no I/O, threads, clocks or logging), and without OpenCV, so
# that a process loads OpenCV only for what needs it (the module below).
add_library(uavtrack_detect STATIC)
target_sources(uavtrack_detect PRIVATE src/range_image.cpp)
target_sources(uavtrack_detect PRIVATE src/small_blobs.cpp)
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
target_include_directories(uavtrack_detect PUBLIC include)
target_link_libraries(uavtrack_detect PUBLIC uavtrack_core)
uavtrack_position_independent(uavtrack_detect)
uavtrack_warnings(uavtrack_detect)

# What is built on OpenCV: the YOLOv5 detector and the picture of a detection. Tests link it;
# the commands reach it through the module.
add_library(uavtrack_detect_opencv STATIC)
target_sources(uavtrack_detect_opencv PRIVATE src/yolo_letterbox.cpp)
target_sources(uavtrack_detect_opencv PRIVATE src/yolo_decode.cpp)
target_sources(uavtrack_detect_opencv PRIVATE src/yolo_detector.cpp)
target_sources(uavtrack_detect_opencv PRIVATE src/detection_picture.cpp)
target_link_libraries(uavtrack_detect_opencv PUBLIC uavtrack_detect opencv_core opencv_imgproc
                                                    opencv_dnn)
uavtrack_position_independent(uavtrack_detect_opencv)
uavtrack_warnings(uavtrack_detect_opencv)

# The OpenCV module (opencv_module.hpp), loaded by a process when it first needs it. It carries
# its own copy of what it uses of detect/ and core/, bound inside it: it exports one symbol.
add_library(uavtrack_opencv MODULE src/opencv_module.cpp)
target_link_libraries(uavtrack_opencv PRIVATE uavtrack_detect_opencv)
target_compile_definitions(uavtrack_opencv PRIVATE UAVTRACK_VERSION="${PROJECT_VERSION}")
set_target_properties(uavtrack_opencv PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  # Beside the build's executables' ../lib/uavtrack, where they look for it first.
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/uavtrack)
target_link_options(uavtrack_opencv PRIVATE LINKER:--exclude-libs,ALL)
uavtrack_warnings(uavtrack_opencv)
install(TARGETS uavtrack_opencv LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/uavtrack)
