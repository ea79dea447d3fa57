#include "detection_timing.hpp"

#include <algorithm>
#include <chrono>

#include "capture_scans.hpp"
#include "detection_stage.hpp"

namespace uavtrack::pipeline {

DetectionTiming time_detection_runs(const std::vector<std::vector<core::Point>>& scans,
                                    const std::vector<core::TimeNs>& times, int runs) {
  DetectionTiming r;
  DetectionStageConfig dc;
  dc.every_scans = 1;  // time every image; detection runs normally come every 10 scans
  DetectionStage stage(dc);
  using clock = std::chrono::steady_clock;
  double total = 0.0, image_total = 0.0, pixels_total = 0.0;
  for (std::size_t i = 0; i < scans.size() && i < times.size() && r.runs < runs; ++i) {
    const core::ScanView view{times[i], scans[i]};
    const bool warm = i >= static_cast<std::size_t>(dc.integrate_scans);
    const auto t0 = clock::now();
    stage.on_scan(view, true);
    const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
    if (!warm) continue;
    const auto t1 = clock::now();
    const detect::RangeImage img = stage.image(times[i], stage.run_content());
    const auto t2 = clock::now();
    stage.image(times[i], detect::RangeImageContent::pixels);
    image_total += std::chrono::duration<double, std::milli>(t2 - t1).count();
    pixels_total += std::chrono::duration<double, std::milli>(clock::now() - t2).count();
    r.points_per_image = static_cast<int>(img.points().size());
    total += ms;
    r.max_ms = std::max(r.max_ms, ms);
    ++r.runs;
  }
  if (r.runs > 0) {
    r.mean_ms = total / r.runs;
    r.image_mean_ms = image_total / r.runs;
    r.pixels_mean_ms = pixels_total / r.runs;
  }
  return r;
}

DetectionTiming time_detection_on_recording(const std::string& path, int runs, std::string& error) {
  std::vector<std::vector<core::Point>> scans;
  std::vector<core::TimeNs> times;
  error = for_each_scan(path, core::ScanAssemblerConfig{}, [&](const core::ScanView& v) {
    if (scans.size() < 3000) {
      scans.emplace_back(v.points.begin(), v.points.end());
      times.push_back(v.t_ns);
    }
  });
  if (!error.empty()) return {};
  return time_detection_runs(scans, times, runs);
}

}  // namespace uavtrack::pipeline
