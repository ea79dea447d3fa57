#pragma once
// Per-scan cost of the dual tracker with full windows, side by side with the reference approach.

#include <cstdint>
#include <string>

namespace uavtrack::bench {

struct TrackerBenchOptions {
  int scans = 400;        // measured scans (after warm-up)
  int warmup_scans = 60;  // fills both windows
  int reference_scans = 40;
  std::uint64_t seed = 7;
};

struct TrackerBenchResult {
  double dual_us_median = 0.0;
  double dual_us_p99 = 0.0;
  double reference_us_median = 0.0;
  double speedup = 0.0;
  double allocs_per_scan = 0.0;
  int points_per_scan = 0;
  int ast_window = 0;
  int adt_window = 0;
  int scans = 0;
};

TrackerBenchResult run_tracker_bench(const TrackerBenchOptions& options);
std::string to_json(const TrackerBenchResult& r);

}  // namespace uavtrack::bench
