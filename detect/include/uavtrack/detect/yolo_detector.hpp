#pragma once
// The YOLOv5 detector for users who bring their own ONNX model (we ship none): the range image
// letterboxed into the network (yolo_letterbox.hpp), the output decoded and thinned by NMS
// (yolo_decode.hpp), the boxes mapped back to range-image pixels, and the shared box-to-3D step
// (box_to_3d.hpp) gives the start: the best box whose points hold a cluster of the UAV's size,
// clear of the ground seen around it (ground_clearance.hpp).

#include <cstdint>
#include <memory>
#include <opencv2/dnn/dnn.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uavtrack/detect/box.hpp"
#include "uavtrack/detect/box_to_3d.hpp"
#include "uavtrack/detect/detector.hpp"
#include "uavtrack/detect/ground_clearance.hpp"
#include "uavtrack/detect/yolo_config.hpp"

namespace uavtrack::detect {

class YoloDetector final : public Detector {
 public:
  // net: a loaded network whose output has YOLOv5's layout (make_yolo_detector checks it);
  // config: checked by validate().
  YoloDetector(cv::dnn::Net net, YoloConfig config, ClusterConfig cluster, UavSizeConfig size,
               GroundClearanceConfig ground = {});

  std::optional<Detection> detect(const RangeImage& image) override;
  std::string_view name() const override { return "yolo"; }

  // The network's boxes for class_id after NMS, in pixels of `image` (CV_8UC1), best first:
  // what detect() tries in turn, and what a picture of the detection shows.
  std::vector<Box> boxes(const cv::Mat& image);
  std::vector<Box> boxes(const Raster<std::uint8_t>& image);

  const YoloConfig& config() const { return config_; }
  // Runs where the network failed (an OpenCV error, an output of the wrong layout): counted,
  // no detection; the last reason is kept for the status.
  std::uint64_t failed_runs() const { return failed_runs_; }
  const std::string& last_failure() const { return last_failure_; }

 private:
  cv::dnn::Net net_;
  YoloConfig config_;
  ClusterConfig cluster_;
  UavSizeConfig size_;
  GroundClearanceConfig ground_;
  cv::Mat blob_;  // the network input, reused from run to run
  std::uint64_t failed_runs_ = 0;
  std::string last_failure_;
};

struct YoloDetectorLoad {
  std::unique_ptr<YoloDetector> detector;  // null on error
  std::string error;  // names the file and what is wrong with it or with the settings
};

// Checks the settings, reads the model file (the only file the detector reads, once, at start),
// loads it with OpenCV's ONNX importer and runs one pass on a blank input to check that the
// input size fits and that the output has YOLOv5's layout with a score for class_id.
YoloDetectorLoad make_yolo_detector(const YoloConfig& config, const ClusterConfig& cluster,
                                    const UavSizeConfig& size,
                                    const GroundClearanceConfig& ground = {});

}  // namespace uavtrack::detect
