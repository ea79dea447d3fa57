#include "uavtrack/detect/yolo_detector.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <utility>

#include "uavtrack/detect/yolo_decode.hpp"
#include "uavtrack/detect/yolo_letterbox.hpp"

namespace uavtrack::detect {

namespace {

// The first of the network's outputs with YOLOv5's layout (an export may add raw head outputs).
// Empty and `error` set when none has it; `failed` set when the pass itself threw.
cv::Mat run_network(cv::dnn::Net& net, const cv::Mat& blob, int class_id, std::string& error,
                    bool& failed) {
  std::vector<cv::Mat> outputs;
  failed = false;
  try {
    net.setInput(blob);
    net.forward(outputs, net.getUnconnectedOutLayersNames());
  } catch (const cv::Exception& e) {
    failed = true;
    error = "the network failed: " + e.err;
    return {};
  }
  for (const auto& out : outputs) {
    if (check_yolov5_output(out, class_id).empty()) return out;
  }
  error = outputs.empty() ? "the network gave no output"
                          : check_yolov5_output(outputs.front(), class_id);
  if (error.rfind("an ", 0) == 0 || error.rfind("a ", 0) == 0) error = "expected " + error;
  return {};
}

}  // namespace

YoloDetector::YoloDetector(cv::dnn::Net net, YoloConfig config, ClusterConfig cluster,
                           UavSizeConfig size, GroundClearanceConfig ground)
    : net_(std::move(net)),
      config_(std::move(config)),
      cluster_(cluster),
      size_(size),
      ground_(ground) {}

std::vector<Box> YoloDetector::boxes(const cv::Mat& image) {
  if (image.empty()) return {};
  const Letterbox lb = make_letterbox(image.size(), {config_.input_width, config_.input_height});
  make_input_blob(image, lb, config_.channels, blob_);
  std::string error;
  bool failed = false;
  const cv::Mat output = run_network(net_, blob_, config_.class_id, error, failed);
  if (output.empty()) {
    ++failed_runs_;
    last_failure_ = error;
    return {};
  }
  const auto confidence = static_cast<float>(config_.confidence);
  const auto kept = suppress_overlaps(decode_yolov5(output, config_.class_id, confidence),
                                      confidence, static_cast<float>(config_.iou));
  std::vector<Box> out;
  out.reserve(kept.size());
  for (const auto& c : kept) {
    const cv::Rect rect = to_image_rect(c.box, lb);
    if (!rect.empty())
      out.push_back({PixelRect{rect.x, rect.y, rect.width, rect.height}, c.score, c.class_id});
  }
  return out;
}

std::vector<Box> YoloDetector::boxes(const Raster<std::uint8_t>& image) {
  if (image.empty()) return {};
  // A header over the image's pixels: nothing is copied, and the network only reads them.
  const cv::Mat pixels(image.height(), image.width(), CV_8UC1,
                       const_cast<std::uint8_t*>(image.data()));
  return boxes(pixels);
}

std::optional<Detection> YoloDetector::detect(const RangeImage& image) {
  for (const Box& box : boxes(image.image())) {
    auto d = box_to_detection(image, box, cluster_, size_);
    if (d && clear_of_ground(image, *d, ground_)) return d;
  }
  return std::nullopt;
}

YoloDetectorLoad make_yolo_detector(const YoloConfig& config, const ClusterConfig& cluster,
                                    const UavSizeConfig& size,
                                    const GroundClearanceConfig& ground) {
  YoloDetectorLoad out;
  const std::string model = "YOLO model '" + config.model_path + "' (detect.yolo.model_path)";
  if (auto errors = validate(config); !errors.empty()) {
    for (auto& e : errors) e.parameter = "detect.yolo." + e.parameter;
    out.error = "YOLO detector settings: " + core::describe(errors);
    return out;
  }
  if (auto errors = validate(ground); !errors.empty()) {
    out.error = "YOLO detector ground clearance: " + core::describe(errors);
    return out;
  }
  std::ifstream in(config.model_path, std::ios::binary);
  if (!in) {
    out.error = model + ": cannot open: " + std::strerror(errno);
    return out;
  }
  const std::vector<uchar> bytes{std::istreambuf_iterator<char>(in),
                                 std::istreambuf_iterator<char>()};
  if (bytes.empty()) {
    out.error = model + ": the file is empty";
    return out;
  }
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(bytes);
  } catch (const cv::Exception& e) {
    out.error = model + ": not an ONNX model OpenCV can load: " + e.err;
    return out;
  }
  if (net.empty()) {
    out.error = model + ": OpenCV's ONNX importer gave an empty network";
    return out;
  }
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);

  const cv::Mat blank(std::vector<int>{1, config.channels, config.input_height, config.input_width},
                      CV_32F, cv::Scalar(0.0));
  std::string error;
  bool failed = false;
  if (run_network(net, blank, config.class_id, error, failed).empty()) {
    out.error = failed ? model + " on a 1 x " + std::to_string(config.channels) + " x " +
                             std::to_string(config.input_height) + " x " +
                             std::to_string(config.input_width) +
                             " input (detect.yolo.channels, input_height and input_width must "
                             "match the export): " +
                             error
                       : model + ": " + error;
    return out;
  }
  out.detector = std::make_unique<YoloDetector>(std::move(net), config, cluster, size, ground);
  return out;
}

}  // namespace uavtrack::detect
