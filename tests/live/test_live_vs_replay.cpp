// Live versus replay: the emulator streams a capture over UDP on loopback into the live path
// (device session, tracking pipeline) while tcpdump and our recorder record it; the states of the
// live run and of replaying either recording are identical.

#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "live_ingest.hpp"
#include "replay.hpp"
#include "synthetic_capture.hpp"
#include "tcpdump.hpp"
#include "temp_dir.hpp"
#include "trajectory_files.hpp"
#include "uavtrack/driver/emulator/capture_packet_feed.hpp"
#include "uavtrack/driver/emulator/emulator.hpp"

using namespace uavtrack;
using namespace std::chrono_literals;

namespace {
template <typename F>
bool wait_until(F&& done, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}
}  // namespace

TEST_CASE("live and replayed states of the same packets are identical") {
  TempDir dir("live-vs-replay");
  capture::SyntheticCaptureSpec spec;
  spec.stream.seed = 17;
  spec.stream.background_points = 2000;
  spec.trajectory = synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0);
  spec.seconds = 1.5;
  REQUIRE(
      capture::write_synthetic_capture(spec, dir.file("source.pcap"), dir.file("truth.tum")).ok);
  const Eigen::Vector3d start(14.0, 0.0, 1.5);

  // The live path: session -> pipeline (live mode: a full ring drops, never waits) -> TUM.
  pipeline::OutputFile live_tum(dir.file("live.tum"));
  REQUIRE(live_tum.ok());
  pipeline::TumWriter live_writer(live_tum.get());
  pipeline::PipelineConfig pc;
  pc.tracker = synthetic::tracker_config_for(spec.stream);
  pipeline::TrackingPipeline pipe(pc, {&live_writer});
  pipe.command_start(start);
  pipe.start();
  driver::RotatingPcapWriter ours(dir.file("ours.pcap"), {});
  driver::DeviceSessionConfig sc;
  sc.broadcast_bind = sc.host_bind = "127.0.0.1";
  sc.broadcast_port = sc.cmd_port = sc.data_port = 0;
  sc.session.device_cmd_port = 0;  // the source port of the broadcast
  live::LiveIngest ingest(sc, &pipe, &ours);

  driver::emulator::EmulatorConfig ec;
  ec.broadcast_to = {{127, 0, 0, 1}, ingest.broadcast_port()};
  ec.broadcast_interval = driver::Millis(100);
  driver::emulator::EmulatorNetConfig net;
  net.device_ip = "127.0.0.2";
  net.cmd_port = 0;
  auto feed = std::make_shared<driver::emulator::CapturePacketFeed>(dir.file("source.pcap"),
                                                                    driver::CaptureFilter{});
  REQUIRE(feed->ok());
  {
    Tcpdump tcpdump(dir.file("tcpdump.pcap"), dir.file("tcpdump.log"), ingest.data_port());
    driver::emulator::Emulator emulator(ec, feed, net);
    ingest.start();
    emulator.start();
    REQUIRE(wait_until([&] { return feed->finished(); }, 10s));
    std::this_thread::sleep_for(200ms);  // the last datagrams cross loopback
    emulator.stop();
    ingest.stop();
    tcpdump.stop();
  }
  pipe.finish();
  ours.flush();
  std::fflush(live_tum.get());
  const auto live = pipe.counters();
  CHECK(feed->sent() == 3750);  // 1.5 s * 2,500 packets/s
  // Every packet but those held back while the stream's clock was confirmed.
  CHECK(live.decoder.packets + live.decoder.time.unconfirmed == 3750);
  CHECK(live.decoder.time.dropped() == live.decoder.time.unconfirmed);
  CHECK(live.ring_drops == 0);
  CHECK(live.decoder.imu_packets > 100);  // the emulator's own IMU stream at 200 Hz

  const auto replay_of = [&](const std::string& capture, const std::string& out) {
    replay::ReplayRequest q;
    q.capture = capture;
    q.filter.data_port = ingest.data_port();
    q.filter.source_ip = driver::parse_ipv4_host_order("127.0.0.2");
    q.init = start;
    q.pipeline.tracker = pc.tracker;
    q.out_tum = out;
    q.progress = false;
    return replay::run_replay(q);
  };
  const auto from_tcpdump = replay_of(dir.file("tcpdump.pcap"), dir.file("tcpdump.tum"));
  const auto from_ours = replay_of(dir.file("ours.pcap"), dir.file("ours.tum"));
  REQUIRE(from_tcpdump.exit_code == 0);
  REQUIRE(from_ours.exit_code == 0);
  CHECK(from_tcpdump.pipeline.decoder.packets == live.decoder.packets);
  CHECK(from_ours.pipeline.decoder.packets == live.decoder.packets);
  const std::string live_states = slurp(dir.file("live.tum"));
  CHECK(std::count(live_states.begin(), live_states.end(), '\n') == 150);
  CHECK(slurp(dir.file("tcpdump.tum")) == live_states);
  CHECK(slurp(dir.file("ours.tum")) == live_states);
}
