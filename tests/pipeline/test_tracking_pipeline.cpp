#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include "synthetic_capture.hpp"
#include "tracking_pipeline.hpp"

using namespace uavtrack;

namespace {
struct Collect final : pipeline::StateSink {
  std::vector<pipeline::PublishedState> states;
  void on_state(const pipeline::PublishedState& s) override { states.push_back(s); }
};

// A sink read from the test thread while the tracker thread writes it.
struct Count final : pipeline::StateSink {
  mutable std::mutex m;
  std::size_t n = 0;
  void on_state(const pipeline::PublishedState&) override {
    const std::lock_guard lock(m);
    ++n;
  }
  std::size_t get() const {
    const std::lock_guard lock(m);
    return n;
  }
  // Waits up to 5 s for `want` states; returns the count then.
  std::size_t wait_for(std::size_t want) const {
    for (int i = 0; i < 500 && get() < want; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return get();
  }
};

const Eigen::Vector3d kStart(14.0, 0.0, 1.5);

// 1.5 s of a UAV on a 5 m/s circle, as Horizon data-packet payloads.
std::vector<std::vector<std::uint8_t>> circle_packets(std::uint64_t seed) {
  synthetic::StreamConfig c;
  c.seed = seed;
  c.background_points = 2000;
  capture::SyntheticPacketStream stream(c, synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0));
  std::vector<std::vector<std::uint8_t>> out;
  for (int s = 0; s < 150; ++s) {
    const std::string e = stream.next_scan([&](std::span<const std::uint8_t> p, core::TimeNs) {
      out.emplace_back(p.begin(), p.end());
    });
    REQUIRE(e.empty());
  }
  return out;
}

std::vector<pipeline::PublishedState> run(const std::vector<std::vector<std::uint8_t>>& packets,
                                          pipeline::PipelineConfig config) {
  Collect sink;
  pipeline::TrackingPipeline p(config, {&sink});
  p.command_start(kStart);
  p.start();
  for (const auto& d : packets) p.push_datagram(d, pipeline::monotonic_ns());
  p.finish();
  const auto c = p.counters();
  // Every packet went on, but the first ones, held back while the stream's clock was confirmed.
  CHECK(c.decoder.packets + c.decoder.time.unconfirmed == packets.size());
  CHECK(c.states == sink.states.size());
  return sink.states;
}
}  // namespace

TEST_CASE("datagrams through the ring and the tracker thread become one state per scan") {
  const auto packets = circle_packets(21);
  pipeline::PipelineConfig config;
  config.tracker = synthetic::tracker_config_for(synthetic::StreamConfig{});
  config.wait_when_full = true;
  const auto states = run(packets, config);
  // 150 scans of 25 packets each; the last scan is emitted at finish().
  REQUIRE(states.size() == 150);
  const synthetic::Trajectory truth = synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0);
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& s = states[i];
    CHECK(s.sequence == i + 1);
    CHECK(s.latency_ns >= 0);
    REQUIRE(s.state.has_estimate);
    const double t = core::to_seconds(s.state.t_ns - 1'000'000'000);
    if (t < 0.3) continue;
    sum2 += (s.state.position - truth(t)).squaredNorm();
    ++n;
  }
  CHECK(std::sqrt(sum2 / n) < 0.05);
}

TEST_CASE("the same datagrams give the same states, whatever the ring size and timing") {
  const auto packets = circle_packets(22);
  pipeline::PipelineConfig a, b;
  a.wait_when_full = b.wait_when_full = true;
  b.ring_blocks = 16;  // the producer waits often
  const auto sa = run(packets, a);
  const auto sb = run(packets, b);
  REQUIRE(sa.size() == sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    CHECK(sa[i].state.t_ns == sb[i].state.t_ns);
    CHECK(sa[i].state.position == sb[i].state.position);
    CHECK(sa[i].state.covariance == sb[i].state.covariance);
  }
}

TEST_CASE("live mode: a full ring drops and counts, never blocks, commands reach the tracker") {
  const auto packets = circle_packets(23);
  pipeline::PipelineConfig config;
  config.ring_blocks = 8;
  Collect sink;
  pipeline::TrackingPipeline p(config, {&sink});
  for (int i = 0; i < 20; ++i) p.push_datagram(packets[static_cast<std::size_t>(i)], 1);
  // The tracker thread is not running yet: what the decoder passes on beyond 8 blocks is dropped.
  CHECK(p.counters().ring_drops == 20 - p.counters().decoder.time.unconfirmed - 8);
  CHECK(p.counters().ring_high_water == 8);
  p.start();
  p.command_reset();
  p.finish();
  REQUIRE_FALSE(sink.states.empty());
  for (const auto& s : sink.states) CHECK(s.state.status == core::TrackStatus::waiting);
}

TEST_CASE("live mode: a scan's state comes when the datagram that closes it arrives") {
  // The tracker thread is woken once per scan, not per datagram; this checks that the wake-up
  // still comes with the first datagram of the next scan, without finish() or more traffic.
  const auto packets = circle_packets(24);  // 25 packets per 10 ms scan
  pipeline::PipelineConfig config;
  Count sink;
  pipeline::TrackingPipeline p(config, {&sink});
  p.start();
  for (int i = 0; i < 50; ++i) p.push_datagram(packets[static_cast<std::size_t>(i)], 1);
  CHECK(sink.wait_for(1) == 1);  // scan 0, closed by packet 25; scan 1 is still open
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK(sink.get() == 1);
  p.push_datagram(packets[50], 1);
  CHECK(sink.wait_for(2) == 2);
  for (int i = 51; i < 100; ++i) p.push_datagram(packets[static_cast<std::size_t>(i)], 1);
  CHECK(sink.wait_for(3) == 3);
  p.stop();
}
