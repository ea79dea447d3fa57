// The YOLOv5 detector end to end through OpenCV's DNN module, on tiny ONNX graphs this test
// writes (make_yolo_plumbing_model.py, Debian's python3-onnx). The graphs are NOT trained
// detectors: their output rows are fixed by the test (one of them also depends on the input),
// laid out as YOLOv5's 1 x N x (5 + classes). This tests the plumbing (loading, letterbox and
// blob, decoding, NMS, boxes back to range-image pixels, box to 3D start), not detection quality.

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "uavtrack/detect/range_image.hpp"
#include "uavtrack/detect/yolo_detector.hpp"
#include "uavtrack/detect/yolo_letterbox.hpp"

using namespace uavtrack;
using namespace uavtrack::detect;

namespace {

constexpr core::TimeNs kImageTime = 5 * core::kNsPerSecond;
constexpr int kInputWidth = 512;  // 1024 x 275 in: scale 0.5, 512 x 138, 11 rows padding above
constexpr int kInputHeight = 160;
constexpr int kUavClass = 1;  // of three classes

// A model row: box in network input pixels, objectness, the three class scores.
struct Row {
  cv::Rect2f box;
  float objectness;
  float classes[3];
};

// The scene: a 0.3 m UAV-sized cube of 7 x 7 x 7 points centred at (10, 2, 0.5) and a wall of
// 4 x 2 m at x = 20 m to the right of it; every point at the image's time.
const Eigen::Vector3d kUavCentre(10.0, 2.0, 0.5);
constexpr int kUavPoints = 343;

std::vector<core::Point> scene() {
  std::vector<core::Point> pts;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 7; ++k) {
        pts.push_back({static_cast<float>(kUavCentre.x() - 0.15 + 0.05 * i),
                       static_cast<float>(kUavCentre.y() - 0.15 + 0.05 * j),
                       static_cast<float>(kUavCentre.z() - 0.15 + 0.05 * k), 200, 0, kImageTime});
      }
  for (int j = 0; j <= 80; ++j)
    for (int k = 0; k <= 40; ++k) {
      pts.push_back({20.0F, static_cast<float>(-6.0 + 0.05 * j),
                     static_cast<float>(-1.0 + 0.05 * k), 80, 0, kImageTime});
    }
  return pts;
}

// The range image's pixels as OpenCV sees them (a header, no copy), and a rect as the boxes hold
// it.
cv::Mat as_mat(const Raster<std::uint8_t>& image) {
  return {image.height(), image.width(), CV_8UC1, const_cast<std::uint8_t*>(image.data())};
}
PixelRect as_pixels(const cv::Rect& r) { return {r.x, r.y, r.width, r.height}; }

// The pixels of the UAV's points in the image, grown by 3 pixels on each side.
cv::Rect uav_rect(const RangeImage& image) {
  int u0 = image.width(), v0 = image.height(), u1 = -1, v1 = -1;
  for (const auto& p : image.points()) {
    if (p.reflectivity != 200) continue;
    int u = 0, v = 0;
    REQUIRE(image.project(p.x, p.y, p.z, u, v));
    u0 = std::min(u0, u);
    v0 = std::min(v0, v);
    u1 = std::max(u1, u + 1);
    v1 = std::max(v1, v + 1);
  }
  REQUIRE(u1 > u0);
  return {u0 - 3, v0 - 3, u1 - u0 + 6, v1 - v0 + 6};
}

// An image rect in input pixels of the letterbox (exact at scale 0.5).
cv::Rect2f to_input(const cv::Rect& r, const Letterbox& lb) {
  return {static_cast<float>(r.x * lb.scale + lb.pad_left),
          static_cast<float>(r.y * lb.scale + lb.pad_top), static_cast<float>(r.width * lb.scale),
          static_cast<float>(r.height * lb.scale)};
}

// Writes a plumbing model whose output rows are `rows` (columns per row: `columns`, 8 for
// three classes); gain_row >= 0 adds the mean of the input's last channel to that row's
// objectness.
std::string write_model(const TempDir& dir, const std::string& name,
                        const std::vector<std::vector<float>>& rows, int gain_row = -1,
                        int channels = 3) {
  std::ostringstream r;
  r.precision(9);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) r << (i ? "," : "") << row[i];
    r << ';';
  }
  const std::string path = dir.file(name);
  const std::string cmd = std::string(UAVTRACK_DEBIAN_PYTHON) + " '" + UAVTRACK_YOLO_MODEL_SCRIPT +
                          "' --out '" + path + "' --width " + std::to_string(kInputWidth) +
                          " --height " + std::to_string(kInputHeight) + " --channels " +
                          std::to_string(channels) + " --rows '" + r.str() + "' --gain-row " +
                          std::to_string(gain_row);
  REQUIRE(std::system(cmd.c_str()) == 0);
  return path;
}

std::vector<float> values(const Row& row) {
  const cv::Rect2f& b = row.box;
  return {b.x + b.width / 2, b.y + b.height / 2, b.width,        b.height,
          row.objectness,    row.classes[0],     row.classes[1], row.classes[2]};
}

YoloConfig config_for(const std::string& model, int channels = 3) {
  YoloConfig c;
  c.model_path = model;
  c.input_width = kInputWidth;
  c.input_height = kInputHeight;
  c.channels = channels;
  c.class_id = kUavClass;
  c.confidence = kYoloIndoor.confidence;  // 0.6
  c.iou = kYoloIndoor.iou;                // 0.6
  return c;
}

// Mean of one channel of the blob the detector gives the network (the network's own mean, in
// float, differs from it by a few 1e-4: scores are compared with a margin of 2e-3, well below the
// 0.06 the padding alone adds).
double blob_channel_mean(const cv::Mat& image, int channels, int channel) {
  const cv::Mat blob =
      make_input_blob(image, make_letterbox(image.size(), {kInputWidth, kInputHeight}), channels);
  const cv::Mat plane(kInputHeight, kInputWidth, CV_32F,
                      const_cast<float*>(blob.ptr<float>(0, channel)));
  return cv::mean(plane)[0];
}

}  // namespace

TEST_CASE("a model with YOLOv5's output layout gives its box in image pixels and the 3D start") {
  TempDir dir("yolo-detector");
  const auto pts = scene();
  const RangeImage image = build_range_image(pts, RangeImageConfig{}, kImageTime);
  const Letterbox lb = make_letterbox(as_mat(image.image()).size(), {kInputWidth, kInputHeight});
  REQUIRE(lb.scale == Approx(0.5));

  const cv::Rect uav = uav_rect(image);
  const cv::Rect wall(600, 110, 100, 50);  // wall only: a cluster too large for a UAV
  const cv::Rect2f uav_in = to_input(uav, lb);
  const cv::Rect2f wall_in = to_input(wall, lb);
  const std::vector<Row> rows = {
      {uav_in, 0.95F, {0.05F, 0.9F, 0.05F}},                    // 0: the UAV, 0.855
      {uav_in + cv::Point2f(1, 0), 0.85F, {0.0F, 0.9F, 0.0F}},  // 1: the same, worse: NMS
      {wall_in, 0.99F, {0.95F, 0.3F, 0.0F}},                    // 2: another class
      {uav_in, 0.3F, {0.0F, 0.9F, 0.0F}},                       // 3: below the confidence
      {wall_in, 0.86F, {0.0F, 1.0F, 0.0F}},  // 4: 0.86 + the input's mean: best, but no UAV
  };
  std::vector<std::vector<float>> table;
  for (const auto& r : rows) table.push_back(values(r));
  auto load = make_yolo_detector(config_for(write_model(dir, "plumbing.onnx", table, 4)),
                                 ClusterConfig{}, UavSizeConfig{});
  INFO(load.error);
  REQUIRE(load.detector);
  YoloDetector& yolo = *load.detector;
  CHECK(yolo.name() == "yolo");

  const auto boxes = yolo.boxes(image.image());
  REQUIRE(boxes.size() == 2);
  // Row 4: its score proves the network ran on the letterboxed, 1/255-scaled blue channel.
  CHECK(boxes[0].rect == as_pixels(wall));
  CHECK(boxes[0].score ==
        Approx(0.86 + blob_channel_mean(as_mat(image.image()), 3, 2)).margin(2e-3));
  CHECK(boxes[0].class_id == kUavClass);
  CHECK(boxes[1].rect == as_pixels(uav));
  CHECK(boxes[1].score == Approx(0.855));

  // The wall box holds no UAV-sized cluster, so the start comes from the UAV's box.
  const auto d = yolo.detect(image);
  REQUIRE(d);
  CHECK(d->box.rect == as_pixels(uav));
  CHECK(d->score == Approx(0.855));
  CHECK(d->cluster_points == kUavPoints);
  CHECK((d->position - kUavCentre).norm() < 1e-3);
  CHECK(d->velocity.norm() < 1e-9);
  CHECK(yolo.failed_runs() == 0);
}

TEST_CASE("a one-channel model is given the grey range image as it is") {
  TempDir dir("yolo-detector-grey");
  const auto pts = scene();
  const RangeImage image = build_range_image(pts, RangeImageConfig{}, kImageTime);
  const Letterbox lb = make_letterbox(as_mat(image.image()).size(), {kInputWidth, kInputHeight});
  const cv::Rect uav = uav_rect(image);
  const std::vector<std::vector<float>> table = {values({to_input(uav, lb), 0.5F, {0, 1, 0}})};
  auto load = make_yolo_detector(config_for(write_model(dir, "grey.onnx", table, 0, 1), 1),
                                 ClusterConfig{}, UavSizeConfig{});
  INFO(load.error);
  REQUIRE(load.detector);
  const auto boxes = load.detector->boxes(image.image());
  REQUIRE(boxes.size() == 1);
  CHECK(boxes[0].score ==
        Approx(0.5 + blob_channel_mean(as_mat(image.image()), 1, 0)).margin(2e-3));
  const auto d = load.detector->detect(image);
  REQUIRE(d);
  CHECK((d->position - kUavCentre).norm() < 1e-3);
}

TEST_CASE("a model that is missing, not ONNX or not of YOLOv5's layout is refused at start") {
  TempDir dir("yolo-detector-bad");
  const std::vector<float> good_row = {100, 50, 10, 10, 0.9F, 0.1F, 0.9F, 0.0F};

  SECTION("missing file: the path and the reason") {
    const auto load =
        make_yolo_detector(config_for(dir.file("none.onnx")), ClusterConfig{}, UavSizeConfig{});
    CHECK_FALSE(load.detector);
    CHECK(load.error == "YOLO model '" + dir.file("none.onnx") +
                            "' (detect.yolo.model_path): cannot open: No such file or directory");
  }
  SECTION("not an ONNX file") {
    const std::string path = dir.file("text.onnx");
    std::ofstream(path) << "this is not a model\n";
    const auto load = make_yolo_detector(config_for(path), ClusterConfig{}, UavSizeConfig{});
    CHECK_FALSE(load.detector);
    CHECK(load.error.find("'" + path + "' (detect.yolo.model_path): not an ONNX model") !=
          std::string::npos);
  }
  SECTION("an output without class scores") {
    const std::string path = write_model(dir, "five.onnx", {{100, 50, 10, 10, 0.9F}});
    const auto load = make_yolo_detector(config_for(path), ClusterConfig{}, UavSizeConfig{});
    CHECK_FALSE(load.detector);
    CHECK(load.error.find("expected an output of 1 x N x (5 + classes) with at least one class, "
                          "got 1 x 1 x 5") != std::string::npos);
  }
  SECTION("a class_id the model does not have") {
    YoloConfig c = config_for(write_model(dir, "three.onnx", {good_row}));
    c.class_id = 3;
    const auto load = make_yolo_detector(c, ClusterConfig{}, UavSizeConfig{});
    CHECK_FALSE(load.detector);
    CHECK(load.error.find("has 3 classes, class_id 3 needs 4") != std::string::npos);
  }
  SECTION("channels that do not match the export") {
    const auto load = make_yolo_detector(config_for(write_model(dir, "rgb.onnx", {good_row}), 1),
                                         ClusterConfig{}, UavSizeConfig{});
    CHECK_FALSE(load.detector);
    CHECK(load.error.find("on a 1 x 1 x 160 x 512 input") != std::string::npos);
  }
  SECTION("settings out of range are named by their keys") {
    YoloConfig c = config_for(write_model(dir, "ok.onnx", {good_row}));
    c.input_width = 500;
    const auto load = make_yolo_detector(c, ClusterConfig{}, UavSizeConfig{});
    CHECK_FALSE(load.detector);
    CHECK(load.error.find("detect.yolo.input_width") != std::string::npos);
  }
}

TEST_CASE("a box on a UAV-sized object standing low over the floor gives no start") {
  TempDir dir("yolo-detector-ground");
  auto pts = scene();
  // A floor 0.25 m below the cube's bottom (0.35 m), 3 x 3 m around it: too low for a UAV.
  for (int i = -15; i <= 15; ++i)
    for (int j = -15; j <= 15; ++j)
      pts.push_back({static_cast<float>(kUavCentre.x() + 0.1 * i),
                     static_cast<float>(kUavCentre.y() + 0.1 * j), 0.1F, 50, 0, kImageTime});
  const RangeImage image = build_range_image(pts, RangeImageConfig{}, kImageTime);
  const Letterbox lb = make_letterbox(as_mat(image.image()).size(), {kInputWidth, kInputHeight});
  const std::vector<std::vector<float>> table = {
      values({to_input(uav_rect(image), lb), 0.95F, {0.05F, 0.9F, 0.05F}})};
  const std::string model = write_model(dir, "ground.onnx", table);

  auto strict = make_yolo_detector(config_for(model), ClusterConfig{}, UavSizeConfig{},
                                   GroundClearanceConfig{0.3, 1.5});
  INFO(strict.error);
  REQUIRE(strict.detector);
  REQUIRE(strict.detector->boxes(image.image()).size() == 1);
  CHECK_FALSE(strict.detector->detect(image));

  // Asked for 0.2 m only, the same box starts the track on the cube.
  auto bad = make_yolo_detector(config_for(model), ClusterConfig{}, UavSizeConfig{},
                                GroundClearanceConfig{-0.1, 1.5});
  CHECK_FALSE(bad.detector);
  CHECK_THAT(bad.error, Catch::Contains("min_clearance_m"));

  auto low = make_yolo_detector(config_for(model), ClusterConfig{}, UavSizeConfig{},
                                GroundClearanceConfig{0.2, 1.5});
  REQUIRE(low.detector);
  const auto d = low.detector->detect(image);
  REQUIRE(d);
  CHECK(d->cluster_points == kUavPoints);
  CHECK((d->position - kUavCentre).norm() < 1e-3);
}
