#pragma once
// `uavtrack-bench replay`: how much faster than real time a capture replays at --speed max, and
// the peak memory while doing it.

#include <cstdint>
#include <string>

namespace uavtrack::bench {

struct ReplayBenchOptions {
  double seconds = 60.0;  // length of the synthetic capture
  std::string capture;    // an existing capture instead
  // Start of the track (X,Y,Z); empty: the synthetic capture's own start, and for `capture` none
  // (the detector searches, as `uavtrack replay FILE` does).
  std::string init;
};

struct ReplayBenchResult {
  std::string error;
  double capture_seconds = 0.0;
  double capture_mb = 0.0;
  double wall_seconds = 0.0;
  double realtime_factor = 0.0;
  double peak_rss_mb = 0.0;  // of the whole process, the capture writer included
  std::uint64_t packets = 0;
  std::uint64_t states = 0;
};

ReplayBenchResult run_replay_bench(const ReplayBenchOptions& options);
// The benchmark's synthetic capture (a 5 m/s circle among clutter, start 14,0,1.5) and its truth
// at path + ".gt.tum"; "" or the error.
std::string write_bench_capture(const std::string& path, double seconds);
std::string to_json(const ReplayBenchResult& r);

}  // namespace uavtrack::bench
