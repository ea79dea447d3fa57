// The detection worker: a run on its own thread gives the answer the same run gives on the
// caller's thread, reads the scans kept when it was launched (not those kept meanwhile), and a
// detector that throws finds nothing.

#include <catch2/catch.hpp>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "detection_worker.hpp"

using namespace uavtrack;

namespace {

// Answers with the number of points it was given (x) and the thread it ran on.
class CountingDetector final : public detect::Detector {
 public:
  CountingDetector(bool slow, bool throws) : slow_(slow), throws_(throws) {}
  std::optional<detect::Detection> detect(const detect::RangeImage& image) override {
    thread = std::this_thread::get_id();
    if (slow_) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (throws_) throw std::runtime_error("detector failed");
    detect::Detection d;
    d.position.x() = static_cast<double>(image.points().size());
    return d;
  }
  std::string_view name() const override { return "counting"; }
  std::thread::id thread;

 private:
  bool slow_;
  bool throws_;
};

struct Stage {
  CountingDetector* detector = nullptr;
  std::unique_ptr<pipeline::DetectionStage> stage;
};

Stage make_stage(bool slow = false, bool throws = false) {
  Stage s;
  pipeline::DetectionStageConfig c;
  c.integrate_scans = 3;
  c.every_scans = 4;
  c.make_detector = [&s, slow, throws] {
    auto d = std::make_unique<CountingDetector>(slow, throws);
    s.detector = d.get();
    return d;
  };
  s.stage = std::make_unique<pipeline::DetectionStage>(c);
  return s;
}

// Scan k: k + 1 points at 10 m, at time k * 10 ms.
std::vector<core::Point> scan_points(int k) {
  std::vector<core::Point> p(static_cast<std::size_t>(k + 1));
  for (auto& q : p) q = {10.0F, 0.0F, 0.0F, 100, 0, k * 10'000'000LL};
  return p;
}

}  // namespace

TEST_CASE("a run on the worker answers as the same run on the caller's thread") {
  Stage at_once = make_stage();
  Stage handed = make_stage();
  pipeline::DetectionWorker worker(*handed.stage);
  for (int k = 0; k < 4; ++k) {
    const auto p = scan_points(k);
    const core::ScanView v{k * 10'000'000LL, p};
    const bool due_a = at_once.stage->keep(v, true);
    const bool due_b = handed.stage->keep(v, true);
    REQUIRE(due_a == due_b);
    REQUIRE(due_a == (k == 3));  // every fourth scan
  }
  const auto expected = at_once.stage->detect(30'000'000);
  handed.stage->hold(true);
  worker.launch(30'000'000);
  REQUIRE(worker.in_flight());
  const auto got = worker.collect();
  CHECK_FALSE(worker.in_flight());
  REQUIRE(expected);
  REQUIRE(got);
  CHECK(got->position.x() == expected->position.x());
  CHECK(got->position.x() == 2 + 3 + 4);  // the last three scans
  CHECK(handed.detector->thread != std::this_thread::get_id());
  CHECK(handed.stage->counters().runs == 1);
}

TEST_CASE("scans kept while a run is in flight are not what it reads") {
  Stage s = make_stage(/*slow=*/true);
  pipeline::DetectionWorker worker(*s.stage);
  for (int k = 0; k < 4; ++k) {
    const auto p = scan_points(k);
    s.stage->keep({k * 10'000'000LL, p}, true);
  }
  s.stage->hold(true);
  worker.launch(30'000'000);
  // Kept during the 50 ms run: under the hold the oldest scans stay where the run reads them.
  for (int k = 4; k < 7; ++k) {
    const auto p = scan_points(k);
    CHECK_FALSE(s.stage->keep({k * 10'000'000LL, p}, true));
  }
  const auto got = worker.collect();
  s.stage->hold(false);
  REQUIRE(got);
  CHECK(got->position.x() == 2 + 3 + 4);
  // The next run reads the newest three scans.
  const auto p = scan_points(7);
  REQUIRE(s.stage->keep({70'000'000, p}, true));
  const auto next = s.stage->detect(70'000'000);
  REQUIRE(next);
  CHECK(next->position.x() == 6 + 7 + 8);
}

TEST_CASE("a detector that throws on the worker finds nothing") {
  Stage s = make_stage(false, /*throws=*/true);
  pipeline::DetectionWorker worker(*s.stage);
  for (int k = 0; k < 4; ++k) {
    const auto p = scan_points(k);
    s.stage->keep({k * 10'000'000LL, p}, true);
  }
  worker.launch(30'000'000);
  CHECK_FALSE(worker.collect());
}
