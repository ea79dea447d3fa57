#include "tracker_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "alloc_counter.hpp"
#include "reference_tracker.hpp"
#include "synthetic_stream.hpp"
#include "uavtrack/core/dual_tracker.hpp"

namespace uavtrack::bench {

namespace {

struct RecordedScan {
  core::TimeNs t_ns;
  std::vector<core::Point> points;
};

// Scans are generated before timing, so that only tracking is measured.
std::vector<RecordedScan> record(int n, std::uint64_t seed) {
  synthetic::StreamConfig c;
  c.seed = seed;
  c.background_points = 2400;
  for (double a = 0.0; a < 6.28; a += 0.4)  // clutter blobs 0.6 m outside the circle
    c.clutter.emplace_back(9.0 + 5.6 * std::cos(a), 5.6 * std::sin(a), 1.5);
  synthetic::SyntheticStream stream(c, synthetic::circle({9.0, 0.0, 1.5}, 5.0, 2.0));
  std::vector<RecordedScan> scans;
  scans.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto pts = stream.next_scan();
    scans.push_back({stream.scan_time_ns(), {pts.begin(), pts.end()}});
  }
  return scans;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

template <typename Step>
std::vector<double> time_steps(const std::vector<RecordedScan>& scans, int from, int to,
                               Step&& step) {
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(to - from));
  for (int i = from; i < to; ++i) {
    const auto& s = scans[static_cast<std::size_t>(i)];
    const auto t0 = std::chrono::steady_clock::now();
    step(core::ScanView{s.t_ns, s.points});
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return us;
}

}  // namespace

TrackerBenchResult run_tracker_bench(const TrackerBenchOptions& o) {
  const int total = o.warmup_scans + std::max(o.scans, o.reference_scans);
  const std::vector<RecordedScan> scans = record(total, o.seed);
  const Eigen::Vector3d start(14.0, 0.0, 1.5);

  // Full windows: AST 5 and ADT 50 scans, whatever the distance and speed.
  core::DualTrackerConfig c;
  c.ast = {5, 5};
  c.adt = {50, 50};
  core::DualTracker dual(c);
  dual.start(start);
  core::TrackState last;
  for (int i = 0; i < o.warmup_scans; ++i)
    last = dual.step(
        {scans[static_cast<std::size_t>(i)].t_ns, scans[static_cast<std::size_t>(i)].points});
  std::vector<double> dual_us;
  dual_us.reserve(static_cast<std::size_t>(o.scans));
  const std::uint64_t allocs_before = allocation_count();
  for (int i = o.warmup_scans; i < o.warmup_scans + o.scans; ++i) {
    const auto& s = scans[static_cast<std::size_t>(i)];
    const auto t0 = std::chrono::steady_clock::now();
    last = dual.step({s.t_ns, s.points});
    const auto t1 = std::chrono::steady_clock::now();
    dual_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  const std::uint64_t allocs = allocation_count() - allocs_before;

  ReferenceTracker reference(5, 50, 0.2);
  reference.start(start);
  for (int i = 0; i < o.warmup_scans; ++i)
    reference.step(
        {scans[static_cast<std::size_t>(i)].t_ns, scans[static_cast<std::size_t>(i)].points});
  const std::vector<double> ref_us =
      time_steps(scans, o.warmup_scans, o.warmup_scans + o.reference_scans,
                 [&](const core::ScanView& s) { reference.step(s); });

  TrackerBenchResult r;
  r.dual_us_median = percentile(dual_us, 0.5);
  r.dual_us_p99 = percentile(dual_us, 0.99);
  r.reference_us_median = percentile(ref_us, 0.5);
  r.speedup = r.reference_us_median / r.dual_us_median;
  r.allocs_per_scan = static_cast<double>(allocs) / o.scans;
  r.points_per_scan = static_cast<int>(scans.front().points.size());
  r.ast_window = last.ast.window_scans;
  r.adt_window = last.adt.window_scans;
  r.scans = o.scans;
  return r;
}

std::string to_json(const TrackerBenchResult& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"dual_us_median\": %.2f, \"dual_us_p99\": %.2f, \"reference_us_median\": %.2f, "
                "\"speedup\": %.1f, \"allocs_per_scan\": %.3f, \"points_per_scan\": %d, "
                "\"ast_window\": %d, \"adt_window\": %d, \"scans\": %d}",
                r.dual_us_median, r.dual_us_p99, r.reference_us_median, r.speedup,
                r.allocs_per_scan, r.points_per_scan, r.ast_window, r.adt_window, r.scans);
  return buf;
}

}  // namespace uavtrack::bench
