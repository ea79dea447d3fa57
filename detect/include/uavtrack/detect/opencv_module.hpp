#pragma once
// What the OpenCV module (libuavtrack_opencv.so) gives: the parts of detection built on OpenCV,
// the YOLO detector and the picture of a range image with its detections. A process loads it
// when it first needs one of them, so that one that needs neither (a replay or the daemon with
// the built-in detector) does not load OpenCV and the libraries it pulls in, which were about
// three fifths of its start. Only this header's types cross between the module and the process.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uavtrack/detect/box_to_3d.hpp"
#include "uavtrack/detect/detection.hpp"
#include "uavtrack/detect/detector.hpp"
#include "uavtrack/detect/ground_clearance.hpp"
#include "uavtrack/detect/picture.hpp"
#include "uavtrack/detect/range_image.hpp"
#include "uavtrack/detect/yolo_config.hpp"

namespace uavtrack::detect {

struct DetectorLoad {
  std::unique_ptr<Detector> detector;  // null on error
  std::string error;  // names the file and what is wrong with it or with the settings
};

// The layout of what crosses: a module from another build of different types is refused.
struct OpenCvModuleLayout {
  int abi = 1;
  std::size_t range_image = sizeof(RangeImage);
  std::size_t detection = sizeof(Detection);
  std::size_t yolo_config = sizeof(YoloConfig);
  std::size_t detector_load = sizeof(DetectorLoad);
  friend bool operator==(const OpenCvModuleLayout&, const OpenCvModuleLayout&) = default;
};

struct OpenCvModule {
  OpenCvModuleLayout layout;
  const char* version = "";  // the project version it was built as
  // make_yolo_detector (yolo_detector.hpp).
  DetectorLoad (*make_yolo_detector)(const YoloConfig& config, const ClusterConfig& cluster,
                                     const UavSizeConfig& size,
                                     const GroundClearanceConfig& ground) = nullptr;
  // draw_detections (detection_picture.hpp).
  Picture (*draw_detections)(const RangeImage& image, const std::optional<Detection>& detection,
                             const std::vector<Detection>& candidates) = nullptr;
};

// The module's one exported symbol, a function returning its OpenCvModule.
inline constexpr const char* kOpenCvModuleEntry = "uavtrack_opencv_module";
inline constexpr const char* kOpenCvModuleFile = "libuavtrack_opencv.so";

}  // namespace uavtrack::detect
