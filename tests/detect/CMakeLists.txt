# Tests of detect/: range images, detectors, box to 3D.
include(yolo_tests.cmake)
uavtrack_add_test(detect_range_image test_range_image.cpp LIBS uavtrack_detect)
uavtrack_add_test(detect_stable_pixel_sort test_stable_pixel_sort.cpp LIBS uavtrack_detect)
uavtrack_add_test(detect_speck_removal test_speck_removal.cpp LIBS uavtrack_detect)
# Checked against OpenCV, which the range image used before.
uavtrack_add_test(detect_small_blobs test_small_blobs.cpp LIBS uavtrack_detect opencv_core opencv_imgproc)
uavtrack_add_test(detect_nearest_fill test_nearest_fill.cpp LIBS uavtrack_detect)
uavtrack_add_test(detect_polynomial_atan2 test_polynomial_atan2.cpp LIBS uavtrack_detect)
uavtrack_add_test(detect_box_to_3d test_box_to_3d.cpp LIBS uavtrack_detect)
uavtrack_add_test(detect_ground_clearance test_ground_clearance.cpp LIBS uavtrack_detect)
uavtrack_add_test(detect_sparse_track test_sparse_track.cpp LIBS uavtrack_detect)
uavtrack_add_test(detect_builtin_detector test_builtin_detector.cpp LIBS uavtrack_detect)
uavtrack_add_test(detect_voxel_index test_voxel_index.cpp LIBS uavtrack_detect)
target_include_directories(detect_voxel_index PRIVATE ${PROJECT_SOURCE_DIR}/detect/src)
uavtrack_add_test(detect_voxel_neighbours test_voxel_neighbours.cpp LIBS uavtrack_detect)
target_include_directories(detect_voxel_neighbours PRIVATE ${PROJECT_SOURCE_DIR}/detect/src)
uavtrack_add_test(detect_auto_init_pipeline test_auto_init_pipeline.cpp
                  LIBS uavtrack_pipeline uavtrack_synthetic_capture)
uavtrack_add_test(detect_config test_detect_config.cpp LIBS uavtrack_config uavtrack_pipeline)
uavtrack_add_test(detect_yolo_detection_config test_yolo_detection_config.cpp
                  LIBS uavtrack_config uavtrack_pipeline)
target_compile_definitions(detect_yolo_detection_config PRIVATE
  UAVTRACK_DEBIAN_PYTHON="${UAVTRACK_DEBIAN_PYTHON}"
  UAVTRACK_YOLO_MODEL_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/make_yolo_plumbing_model.py")
uavtrack_add_test(detect_detection_picture test_detection_picture.cpp LIBS uavtrack_detect_opencv)
uavtrack_add_test(detect_png_file test_png_file.cpp LIBS uavtrack_detect_command PNG::PNG)
