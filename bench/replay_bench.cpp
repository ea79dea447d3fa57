#include "replay_bench.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "detection_config.hpp"
#include "replay.hpp"
#include "synthetic_capture.hpp"

namespace uavtrack::bench {

namespace {
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}
}  // namespace

constexpr const char* kBenchCaptureStart = "14,0,1.5";  // where the circle below starts

std::string write_bench_capture(const std::string& path, double seconds) {
  capture::SyntheticCaptureSpec spec;
  spec.stream.background_points = 2000;
  for (double a = 0.0; a < 6.28; a += 0.8)
    spec.stream.clutter.emplace_back(9.0 + 5.7 * std::cos(a), 5.7 * std::sin(a), 1.5);
  spec.trajectory = synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0);
  spec.seconds = seconds;
  const auto w = capture::write_synthetic_capture(spec, path, path + ".gt.tum");
  return w.ok ? std::string{} : w.error;
}

ReplayBenchResult run_replay_bench(const ReplayBenchOptions& o) {
  ReplayBenchResult r;
  const auto init =
      replay::parse_xyz(o.init.empty() && o.capture.empty() ? kBenchCaptureStart : o.init);
  if (!o.init.empty() && !init) {
    r.error = "--init " + o.init + ": expected X,Y,Z in metres";
    return r;
  }
  std::string path = o.capture;
  std::filesystem::path temp;
  if (path.empty()) {
    temp = std::filesystem::temp_directory_path() /
           ("uavtrack-bench-replay-" + std::to_string(::getpid()) + ".pcap");
    const std::string error = write_bench_capture(temp.string(), o.seconds);
    if (!error.empty()) {
      r.error = error;
      return r;
    }
    path = temp.string();
  }
  std::error_code ec;
  r.capture_mb = static_cast<double>(std::filesystem::file_size(path, ec)) / 1e6;

  replay::ReplayRequest q;
  q.capture = path;
  q.init = init;
  if (!init) {  // as `uavtrack replay FILE` without a start: the detector searches
    q.pipeline.detection = config::detection_config(config::DaemonConfig{});
    q.pipeline.detection.enabled = true;
  }
  q.progress = false;
  const replay::ReplayResult res = replay::run_replay(q);
  if (!temp.empty()) {
    std::filesystem::remove(temp, ec);
    std::filesystem::remove(temp.string() + ".gt.tum", ec);
  }
  if (res.exit_code != 0) {
    r.error = res.error;
    return r;
  }
  r.capture_seconds = res.capture_seconds;
  r.wall_seconds = res.wall_seconds;
  r.realtime_factor = res.wall_seconds > 0 ? res.capture_seconds / res.wall_seconds : 0.0;
  r.peak_rss_mb = peak_rss_mb();
  r.packets = res.pipeline.decoder.packets;
  r.states = res.states;
  return r;
}

std::string to_json(const ReplayBenchResult& r) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "{\"capture_seconds\": %.2f, \"capture_mb\": %.1f, \"wall_seconds\": %.3f, "
                "\"realtime_factor\": %.1f, \"peak_rss_mb\": %.1f, \"packets\": %llu, "
                "\"states\": %llu}",
                r.capture_seconds, r.capture_mb, r.wall_seconds, r.realtime_factor, r.peak_rss_mb,
                static_cast<unsigned long long>(r.packets),
                static_cast<unsigned long long>(r.states));
  return buf;
}

}  // namespace uavtrack::bench
