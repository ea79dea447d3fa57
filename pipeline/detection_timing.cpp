#include "detection_timing.hpp"

#include <algorithm>
#include <chrono>

#include "capture_scans.hpp"
#include "detection_stage.hpp"
#include "uavtrack/core/static_scene.hpp"

namespace uavtrack::pipeline {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
}  // namespace

DetectionTiming time_detection_runs(const std::vector<std::vector<core::Point>>& scans,
                                    const std::vector<core::TimeNs>& times, int runs) {
  DetectionTiming r;
  // Runs every every_scans scans, as in the pipeline: a run projects the scans that came since the
  // last one, and reuses the pixels of the others.
  const DetectionStageConfig dc;
  // As in the pipeline: the detector reads the tracker's static scene, which the tracker thread
  // teaches every scan; here it learns outside the timed run.
  DetectionStage stage(dc);
  core::StaticScene scene(core::StaticSceneConfig{});
  stage.use_static_scene(&scene);
  // As `uavtrack detect` runs it: the detector teaches a scene of its own within the run.
  DetectionStage own(dc);
  std::vector<core::Point> window;
  detect::RangeImageWorkspace workspace;
  double total = 0.0, own_total = 0.0, image_total = 0.0, pixels_total = 0.0;
  for (std::size_t i = 0; i < scans.size() && i < times.size() && r.runs < runs; ++i) {
    const core::ScanView view{times[i], scans[i]};
    const bool warm = i >= static_cast<std::size_t>(dc.integrate_scans);
    scene.learn(view.points);
    const std::uint64_t before = stage.counters().runs;
    auto t0 = Clock::now();
    stage.on_scan(view, true);
    const double ms = ms_since(t0);
    t0 = Clock::now();
    own.on_scan(view, true);
    const double own_ms = ms_since(t0);
    if (!warm || stage.counters().runs == before) continue;
    // The same window's image built alone, every point projected (no pixels of earlier runs).
    window.clear();
    for (std::size_t k = i + 1 - static_cast<std::size_t>(dc.integrate_scans); k <= i; ++k)
      window.insert(window.end(), scans[k].begin(), scans[k].end());
    // Each build takes over the buffers of the one before, as the stage's runs do.
    t0 = Clock::now();
    detect::RangeImage img =
        detect::build_range_image(window, dc.image, times[i], workspace, stage.run_content());
    image_total += ms_since(t0);
    r.points_per_image = static_cast<int>(img.points().size());
    detect::recycle(std::move(img), workspace);
    t0 = Clock::now();
    detect::RangeImage with_pixels = detect::build_range_image(
        window, dc.image, times[i], workspace, detect::RangeImageContent::pixels);
    pixels_total += ms_since(t0);
    detect::recycle(std::move(with_pixels), workspace);
    total += ms;
    own_total += own_ms;
    r.max_ms = std::max(r.max_ms, ms);
    r.own_scene_max_ms = std::max(r.own_scene_max_ms, own_ms);
    ++r.runs;
  }
  if (r.runs > 0) {
    r.mean_ms = total / r.runs;
    r.own_scene_mean_ms = own_total / r.runs;
    r.image_mean_ms = image_total / r.runs;
    r.pixels_mean_ms = pixels_total / r.runs;
  }
  return r;
}

DetectionTiming time_detection_on_recording(const std::string& path, int runs, std::string& error) {
  std::vector<std::vector<core::Point>> scans;
  std::vector<core::TimeNs> times;
  const DetectionStageConfig dc;
  const auto wanted = static_cast<std::size_t>(dc.integrate_scans + runs * dc.every_scans);
  error = for_each_scan(path, core::ScanAssemblerConfig{}, [&](const core::ScanView& v) {
    if (scans.size() < wanted) {
      scans.emplace_back(v.points.begin(), v.points.end());
      times.push_back(v.t_ns);
    }
  });
  if (!error.empty()) return {};
  return time_detection_runs(scans, times, runs);
}

}  // namespace uavtrack::pipeline
