// The detection stage: a run of the built-in detector builds the range image without its pixels and
// finds what it finds with them; a detector that reads pixels, or build_pixels, gets them; a run
// reuses the pixels earlier runs projected and builds the image of all its points.

#include <algorithm>
#include <catch2/catch.hpp>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "detection_stage.hpp"
#include "synthetic_stream.hpp"

using namespace uavtrack;

namespace {

// Notes how many pixels of its last image are not black; reads the pixels (the interface's
// default).
class PixelReader final : public detect::Detector {
 public:
  explicit PixelReader(int& lit) : lit_(lit) {}
  std::optional<detect::Detection> detect(const detect::RangeImage& image) override {
    const detect::Raster<std::uint8_t>& px = image.image();
    lit_ = static_cast<int>(
        std::count_if(px.data(), px.data() + px.size(), [](std::uint8_t v) { return v != 0; }));
    return std::nullopt;
  }
  std::string_view name() const override { return "pixel reader"; }

 private:
  int& lit_;
};

struct Run {
  std::vector<std::optional<detect::Detection>> answers;
  bool pixels = false;
};

// 120 scans of the synthetic circle flight, a run every 10 scans.
Run run_stage(const pipeline::DetectionStageConfig& c) {
  synthetic::StreamConfig sc;
  sc.slotted = true;
  sc.invalid_fraction = 0.2;
  synthetic::SyntheticStream s(sc, synthetic::circle(Eigen::Vector3d(12, 0, 0.5), 3.0, 3.0));
  pipeline::DetectionStage stage(c);
  Run r;
  for (int i = 0; i < 120; ++i) {
    const auto pts = s.next_scan();
    const auto before = stage.counters().runs;
    const auto d = stage.on_scan({s.scan_time_ns(), pts}, true);
    if (stage.counters().runs != before) r.answers.push_back(d);
  }
  REQUIRE(stage.last_image() != nullptr);
  r.pixels = stage.last_image()->has_pixels();
  return r;
}

}  // namespace

TEST_CASE("a built-in run builds no pixels and finds the same as with them") {
  pipeline::DetectionStageConfig c;
  const Run bare = run_stage(c);
  c.build_pixels = true;
  const Run full = run_stage(c);
  CHECK_FALSE(bare.pixels);
  CHECK(full.pixels);
  REQUIRE(bare.answers.size() == 12);
  REQUIRE(full.answers.size() == bare.answers.size());
  int found = 0;
  for (std::size_t k = 0; k < bare.answers.size(); ++k) {
    REQUIRE(bare.answers[k].has_value() == full.answers[k].has_value());
    if (!bare.answers[k]) continue;
    ++found;
    CHECK(bare.answers[k]->position == full.answers[k]->position);
    CHECK(bare.answers[k]->cluster_points == full.answers[k]->cluster_points);
  }
  CHECK(found > 0);  // the flight is found, so the comparison covers detections
}

TEST_CASE("a detector that reads pixels gets them") {
  pipeline::DetectionStageConfig c;
  int lit = -1;
  c.make_detector = [&lit] { return std::make_unique<PixelReader>(lit); };
  const Run r = run_stage(c);
  CHECK(r.pixels);
  CHECK(lit > 1000);  // it saw the image, not an empty one
}

TEST_CASE(
    "a run that reuses the pixels earlier runs projected builds the image of all its points") {
  for (const bool pixels : {false, true}) {
    pipeline::DetectionStageConfig c;
    c.build_pixels = pixels;
    synthetic::StreamConfig sc;
    sc.slotted = true;  // every scan the same size: a recycled buffer keeps no stale pixels
    sc.invalid_fraction = 0.2;
    synthetic::SyntheticStream s(sc, synthetic::circle(Eigen::Vector3d(12, 0, 0.5), 3.0, 3.0));
    pipeline::DetectionStage stage(c);
    std::deque<std::vector<core::Point>> window;  // the scans a run reads, kept apart
    int compared = 0;
    for (int i = 0; i < 100; ++i) {
      const auto pts = s.next_scan();
      window.emplace_back(pts.begin(), pts.end());
      if (static_cast<int>(window.size()) > c.integrate_scans) window.pop_front();
      const auto before = stage.counters().runs;
      stage.on_scan({s.scan_time_ns(), pts}, true);
      if (stage.counters().runs == before) continue;
      std::vector<core::Point> all;
      for (const auto& w : window) all.insert(all.end(), w.begin(), w.end());
      const detect::RangeImage alone = detect::build_range_image(all, c.image, s.scan_time_ns());
      const detect::RangeImage& run = *stage.last_image();
      REQUIRE(run.points().size() == alone.points().size());
      for (std::size_t k = 0; k < run.points().size(); ++k) {
        REQUIRE(run.points()[k].x == alone.points()[k].x);
        REQUIRE(run.points()[k].t_ns == alone.points()[k].t_ns);
      }
      const detect::PixelRect whole{0, 0, run.width(), run.height()};
      REQUIRE(run.points_in_box(whole) == alone.points_in_box(whole));
      if (pixels) REQUIRE(run.image() == alone.image());
      ++compared;
    }
    CHECK(compared == 10);
  }
}
