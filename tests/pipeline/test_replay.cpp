#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "replay.hpp"
#include "synthetic_capture.hpp"
#include "temp_dir.hpp"

using namespace uavtrack;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A 2 s capture of a 5 m/s circle with its ground truth.
void make_capture(const TempDir& dir) {
  capture::SyntheticCaptureSpec spec;
  spec.stream.seed = 5;
  spec.stream.background_points = 2000;
  spec.trajectory = synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0);
  spec.seconds = 2.0;
  const auto r = capture::write_synthetic_capture(spec, dir.file("c.pcap"), dir.file("c.gt.tum"));
  REQUIRE(r.ok);
  REQUIRE(r.packets == 200 * 25);
}

replay::ReplayRequest request(const TempDir& dir, const std::string& capture,
                              const std::string& out) {
  replay::ReplayRequest q;
  q.capture = capture;
  q.truth = dir.file("c.gt.tum");
  q.init = Eigen::Vector3d(14.0, 0.0, 1.5);
  q.pipeline.tracker = synthetic::tracker_config_for(synthetic::StreamConfig{});
  q.out_tum = out;
  q.progress = false;
  return q;
}
}  // namespace

TEST_CASE("a synthetic capture replays to a track within 5 cm of its ground truth") {
  TempDir dir("replay");
  make_capture(dir);
  const auto q = request(dir, dir.file("c.pcap"), dir.file("c.tum"));
  const auto r = replay::run_replay(q);
  INFO(replay::format_summary(q, r));
  CHECK(r.exit_code == 0);
  CHECK(r.capture.datagrams == 5000);
  // All but the first three, held back while the stream's clock was confirmed.
  CHECK(r.pipeline.decoder.packets == 5000 - 3);
  CHECK(r.pipeline.decoder.time.unconfirmed == 3);
  CHECK(r.states == 200);
  CHECK(r.tum_lines == 200);
  REQUIRE(r.error_vs_truth);
  CHECK_FALSE(r.error_vs_truth->not_available());
  CHECK(r.error_vs_truth->rmse_m < 0.05);
  const std::string summary = replay::format_summary(q, r);
  CHECK_THAT(summary, Catch::Contains("RMSE") && Catch::Contains("4997 point packets") &&
                          Catch::Contains("3 before the stream's clock was confirmed"));
}

TEST_CASE("pcapng from editcap gives identical states, pacing does not change them") {
  TempDir dir("replay-ng");
  make_capture(dir);
  const std::string cmd =
      "editcap -F pcapng '" + dir.file("c.pcap") + "' '" + dir.file("c.pcapng") + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const auto a = replay::run_replay(request(dir, dir.file("c.pcap"), dir.file("a.tum")));
  const auto b = replay::run_replay(request(dir, dir.file("c.pcapng"), dir.file("b.tum")));
  auto paced_q = request(dir, dir.file("c.pcap"), dir.file("p.tum"));
  paced_q.speed = 4.0;  // 2 s of capture in about 0.5 s
  const auto p = replay::run_replay(paced_q);
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  REQUIRE(p.exit_code == 0);
  CHECK(a.tum_lines == 200);
  CHECK(slurp(dir.file("a.tum")) == slurp(dir.file("b.tum")));
  CHECK(slurp(dir.file("a.tum")) == slurp(dir.file("p.tum")));
  CHECK(p.wall_seconds > 0.4);
}

TEST_CASE("a truncated capture: states up to the damage, and an error naming file and record") {
  TempDir dir("replay-cut");
  make_capture(dir);
  const auto full = std::filesystem::file_size(dir.file("c.pcap"));
  std::filesystem::resize_file(dir.file("c.pcap"), full / 2 + 7);
  const auto q = request(dir, dir.file("c.pcap"), dir.file("cut.tum"));
  const auto r = replay::run_replay(q);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.error,
             Catch::Contains("c.pcap") &&
                 Catch::Contains("record 2500"));  // (3,550,019 - 24) / 1,420 bytes a record
  CHECK(r.states >= 99);                           // the first half of the capture was tracked
  CHECK(r.tum_lines == r.states);
}

TEST_CASE("a missing or empty file and a bad truth file are reported, nothing else runs") {
  TempDir dir("replay-missing");
  auto q = request(dir, dir.file("nothing.pcap"), "");
  q.truth.clear();
  auto r = replay::run_replay(q);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.error, Catch::Contains("nothing.pcap"));
  make_capture(dir);
  std::ofstream(dir.file("bad.tum")) << "not a trajectory\n";
  q = request(dir, dir.file("c.pcap"), "");
  q.truth = dir.file("bad.tum");
  r = replay::run_replay(q);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.error, Catch::Contains("bad.tum:1"));
}

TEST_CASE("speed and position arguments parse strictly") {
  CHECK(replay::parse_speed("max") == 0.0);
  CHECK(replay::parse_speed("1") == 1.0);
  CHECK(replay::parse_speed("2.5") == 2.5);
  CHECK_FALSE(replay::parse_speed("0"));
  CHECK_FALSE(replay::parse_speed("-1"));
  CHECK_FALSE(replay::parse_speed("fast"));
  CHECK(replay::parse_xyz("1,2.5,-3")->isApprox(Eigen::Vector3d(1, 2.5, -3)));
  CHECK_FALSE(replay::parse_xyz("1,2"));
  CHECK_FALSE(replay::parse_xyz("1,2,3,4"));
  CHECK_FALSE(replay::parse_xyz("nan,2,3"));
}
