// The pipeline's automatic initialisation on a short synthetic stream: the detector starts the
// track near the UAV, says so in the states, re-acquires after the UAV was hidden, and gives
// the same starts on a second run of the same packets.
#include <algorithm>
#include <catch2/catch.hpp>
#include <memory>
#include <mutex>
#include <optional>

#include "synthetic_capture.hpp"
#include "tracking_pipeline.hpp"

using namespace uavtrack;

namespace {
struct Start {
  core::TimeNs t_ns = 0;
  pipeline::TrackOrigin origin = pipeline::TrackOrigin::none;
  std::optional<Eigen::Vector3d> first_estimate;
  core::TimeNs estimate_t_ns = 0;
};

class Starts final : public pipeline::StateSink {
 public:
  void on_state(const pipeline::PublishedState& s) override {
    if (s.origin != pipeline::TrackOrigin::none && (starts.empty() || s.started_t_ns != last_)) {
      last_ = s.started_t_ns;
      starts.push_back({s.started_t_ns, s.origin, std::nullopt, 0});
    }
    if (!starts.empty() && !starts.back().first_estimate && s.state.has_estimate &&
        s.state.t_ns > starts.back().t_ns) {
      starts.back().first_estimate = s.state.position;
      starts.back().estimate_t_ns = s.state.t_ns;
    }
  }
  std::vector<Start> starts;

 private:
  core::TimeNs last_ = -1;
};

synthetic::StreamConfig stream_config() {
  synthetic::StreamConfig c;
  c.seed = 11;
  c.hidden = {{2.0, 4.0}};  // the UAV is gone for 2 s
  return c;
}

const Eigen::Vector3d kCentre(12.0, 2.0, 0.5);

std::vector<Start> run_stream(double seconds, int handoff_scans = 3) {
  pipeline::PipelineConfig pc;
  pc.detection.handoff_scans = handoff_scans;
  pc.wait_when_full = true;
  pc.tracker.lost_after_s = 0.5;
  pc.detection.enabled = true;
  pc.detection.reacquire = true;
  Starts sink;
  {
    pipeline::TrackingPipeline pipe(pc, {&sink});
    pipe.start();
    capture::SyntheticPacketStream packets(stream_config(), synthetic::circle(kCentre, 1.0, 1.0));
    const int scans = static_cast<int>(seconds / 0.01);
    for (int k = 0; k < scans; ++k) {
      const std::string e =
          packets.next_scan([&](std::span<const std::uint8_t> payload, core::TimeNs) {
            pipe.push_datagram(payload, 0);
          });
      REQUIRE(e.empty());
    }
    pipe.finish();
    const auto c = pipe.counters();
    CHECK(c.detection.runs > 0);
  }
  return sink.starts;
}
}  // namespace

TEST_CASE("the detector starts the track near the UAV and again after it was hidden") {
  const std::vector<Start> starts = run_stream(6.0);
  REQUIRE(starts.size() >= 2);
  const synthetic::SyntheticStream truth(stream_config(), synthetic::circle(kCentre, 1.0, 1.0));
  const auto seconds = [&](core::TimeNs t) { return truth.seconds(t); };
  CHECK(starts[0].origin == pipeline::TrackOrigin::detect);
  CHECK(seconds(starts[0].t_ns) < 1.0);
  REQUIRE(starts[0].first_estimate);
  CHECK((*starts[0].first_estimate - truth.truth_at(seconds(starts[0].estimate_t_ns))).norm() <
        0.3);
  // After the hidden interval [2, 4) s: back within 1 s.
  const auto back = std::find_if(starts.begin(), starts.end(),
                                 [&](const Start& s) { return seconds(s.t_ns) >= 4.0; });
  REQUIRE(back != starts.end());
  CHECK(back->origin == pipeline::TrackOrigin::detect);
  CHECK(seconds(back->t_ns) < 5.0);
}

TEST_CASE("the same packets give the same starts") {
  const auto a = run_stream(1.5);
  const auto b = run_stream(1.5);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].t_ns == b[i].t_ns);
    REQUIRE(a[i].first_estimate);
    REQUIRE(b[i].first_estimate);
    CHECK(*a[i].first_estimate == *b[i].first_estimate);
  }
}

TEST_CASE("a run's answer is taken handoff_scans scans after the scan it looked at") {
  const auto at_once = run_stream(1.5, 0);  // on the tracker thread
  const auto handed = run_stream(1.5, 3);   // on the detection worker
  REQUIRE(!at_once.empty());
  REQUIRE(!handed.empty());
  // The same run found the UAV: its start comes three 10 ms scans later ...
  CHECK(handed[0].t_ns - at_once[0].t_ns == 30'000'000);
  // ... moved on by the detected velocity, so the track still starts on the UAV.
  const synthetic::SyntheticStream truth(stream_config(), synthetic::circle(kCentre, 1.0, 1.0));
  REQUIRE(handed[0].first_estimate);
  CHECK(
      (*handed[0].first_estimate - truth.truth_at(truth.seconds(handed[0].estimate_t_ns))).norm() <
      0.3);
}

TEST_CASE("without automatic initialisation no track starts and a command start says command") {
  pipeline::PipelineConfig pc;
  pc.wait_when_full = true;
  Starts sink;
  pipeline::TrackingPipeline pipe(pc, {&sink});
  pipe.start();
  capture::SyntheticPacketStream packets(stream_config(), synthetic::circle(kCentre, 1.0, 1.0));
  for (int k = 0; k < 100; ++k) {
    if (k == 50) pipe.command_start(kCentre + Eigen::Vector3d(1.0, 0.0, 0.0));
    const std::string e = packets.next_scan([&](std::span<const std::uint8_t> payload,
                                                core::TimeNs) { pipe.push_datagram(payload, 0); });
    REQUIRE(e.empty());
  }
  pipe.finish();
  CHECK(pipe.counters().detection.runs == 0);
  REQUIRE(sink.starts.size() == 1);
  CHECK(sink.starts[0].origin == pipeline::TrackOrigin::command);
  CHECK(pipe.counters().track_origin == pipeline::TrackOrigin::command);
}
