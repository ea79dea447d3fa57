# Tests of the YOLOv5 detector (included by tests/detect/CMakeLists.txt). The plumbing test
# writes tiny ONNX graphs with Debian's interpreter, the one that sees python3-onnx and
# python3-numpy (a python3 earlier on PATH may not).
set(UAVTRACK_DEBIAN_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python that imports Debian's python3-onnx and python3-numpy (YOLO plumbing test)")
execute_process(COMMAND ${UAVTRACK_DEBIAN_PYTHON} -c "import onnx, numpy"
                RESULT_VARIABLE _uavtrack_onnx_missing OUTPUT_QUIET ERROR_QUIET)
if(_uavtrack_onnx_missing)
  message(FATAL_ERROR "${UAVTRACK_DEBIAN_PYTHON} cannot import onnx and numpy, which the YOLO "
                      "detector's test needs: install python3-onnx python3-numpy "
                      "(scripts/install-deps.sh)")
endif()

uavtrack_add_test(detect_yolo_config test_yolo_config.cpp LIBS uavtrack_detect)
foreach(unit yolo_decode yolo_letterbox)
  uavtrack_add_test(detect_${unit} test_${unit}.cpp LIBS uavtrack_detect_opencv)
endforeach()
uavtrack_add_test(detect_yolo_detector test_yolo_detector.cpp LIBS uavtrack_detect_opencv)
target_compile_definitions(detect_yolo_detector PRIVATE
  UAVTRACK_DEBIAN_PYTHON="${UAVTRACK_DEBIAN_PYTHON}"
  UAVTRACK_YOLO_MODEL_SCRIPT="${CMAKE_CURRENT_LIST_DIR}/make_yolo_plumbing_model.py")
