// The OpenCV module's entry: what opencv_module.hpp declares, from this build.
#include "uavtrack/detect/opencv_module.hpp"

#include "uavtrack/detect/detection_picture.hpp"
#include "uavtrack/detect/yolo_detector.hpp"

namespace {

uavtrack::detect::DetectorLoad make_yolo(const uavtrack::detect::YoloConfig& config,
                                         const uavtrack::detect::ClusterConfig& cluster,
                                         const uavtrack::detect::UavSizeConfig& size,
                                         const uavtrack::detect::GroundClearanceConfig& ground) {
  auto loaded = uavtrack::detect::make_yolo_detector(config, cluster, size, ground);
  return {std::move(loaded.detector), std::move(loaded.error)};
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const uavtrack::detect::OpenCvModule*
uavtrack_opencv_module() {
  static const uavtrack::detect::OpenCvModule module{
      {}, UAVTRACK_VERSION, &make_yolo, &uavtrack::detect::draw_detections};
  return &module;
}
