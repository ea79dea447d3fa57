#include "detect_bench.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>

#include "detection_stage.hpp"
#include "json_report.hpp"
#include "synthetic_stream.hpp"
#include "uavtrack/detect/builtin_detector.hpp"
#include "uavtrack/detect/sparse_track.hpp"

namespace uavtrack::detect_cli {

namespace {
// The sparse-track search at its bound: max_points remembered points scattered in a cube. In a
// small cube every pair gathers enough points and the refinement budget ends the search; in a
// large one the speed limit prunes most pairs; in between, every pair's count runs in full.
void bench_sparse_worst(const detect::BuiltinDetectorConfig& c, DetectBenchResult& r) {
  constexpr int kSearches = 10;
  for (const double side : {3.0, 10.0, 30.0}) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<detect::TimedPoint> pts;
    for (int i = 0; i < c.sparse.max_points; ++i)
      pts.push_back({Eigen::Vector3d(20.0 + side * u(rng), side * u(rng), side * u(rng)),
                     -c.sparse.window_s * u(rng)});
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < kSearches; ++k) detect::find_sparse_tracks(pts, c.sparse, c.uav);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
        kSearches;
    if (ms > r.sparse_worst_ms) r.sparse_worst_ms = ms, r.sparse_worst_side_m = side;
  }
  r.sparse_points = c.sparse.max_points;
}
}  // namespace

DetectBenchResult bench_detect(const std::string& capture, int runs) {
  DetectBenchResult r;
  if (capture.empty()) {
    synthetic::StreamConfig sc;
    sc.slotted = true;  // 2,400 points per scan, no-returns as (0,0,0), like the Horizon
    sc.invalid_fraction = 0.2;
    synthetic::SyntheticStream s(sc, synthetic::circle(Eigen::Vector3d(12, 0, 0.5), 3.0, 3.0));
    std::vector<std::vector<core::Point>> scans;
    std::vector<core::TimeNs> times;
    const pipeline::DetectionStageConfig dc;
    const int n = dc.integrate_scans + runs * dc.every_scans;
    scans.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto pts = s.next_scan();
      scans.emplace_back(pts.begin(), pts.end());
      times.push_back(s.scan_time_ns());
    }
    r.timing = pipeline::time_detection_runs(scans, times, runs);
  } else {
    r.timing = pipeline::time_detection_on_recording(capture, runs, r.error);
    if (!r.error.empty()) return r;
  }
  bench_sparse_worst(detect::BuiltinDetectorConfig{}, r);
  return r;
}

void add_detect_bench(CLI::App& bench) {
  struct Args {
    std::string capture;
    int runs = 200;
    config::JsonOutput json;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = bench.add_subcommand(
      "detect", "One detection run: range image of 30 scans and the built-in detector");
  c->add_option("--capture", a->capture, "A capture to take the scans from (default: synthetic)");
  c->add_option("--runs", a->runs, "Detection runs timed")->capture_default_str();
  config::add_json_option(*c, a->json, "The figures");
  c->callback([a] {
    const DetectBenchResult r = bench_detect(a->capture, a->runs);
    if (!r.error.empty()) {
      std::fprintf(stderr, "uavtrack-bench detect: %s\n", r.error.c_str());
      throw CLI::RuntimeError(2);
    }
    char json[512];
    std::snprintf(json, sizeof json,
                  "{\"runs\": %d, \"points_per_image\": %d, \"mean_ms\": %.3f, \"max_ms\": %.3f, "
                  "\"own_scene_mean_ms\": %.3f, \"own_scene_max_ms\": %.3f, "
                  "\"image_mean_ms\": %.3f, \"pixels_mean_ms\": %.3f, \"sparse_points\": %d, "
                  "\"sparse_worst_ms\": %.3f, "
                  "\"sparse_worst_side_m\": %.0f}",
                  r.timing.runs, r.timing.points_per_image, r.timing.mean_ms, r.timing.max_ms,
                  r.timing.own_scene_mean_ms, r.timing.own_scene_max_ms, r.timing.image_mean_ms,
                  r.timing.pixels_mean_ms, r.sparse_points, r.sparse_worst_ms,
                  r.sparse_worst_side_m);
    if (!bench::report_json("detect", a->json, json)) return;
    std::printf(
        "%d detection runs on %d points each, as the pipeline runs them (the tracker's static "
        "scene): %.2f ms mean, %.2f ms max (the range image built alone, every point projected, "
        "%.2f ms; with its pixels, as an image detector reads it, %.2f ms)\n",
        r.timing.runs, r.timing.points_per_image, r.timing.mean_ms, r.timing.max_ms,
        r.timing.image_mean_ms, r.timing.pixels_mean_ms);
    std::printf(
        "the same runs teaching the detector's own static scene, as `uavtrack detect` runs them: "
        "%.2f ms mean, %.2f ms max\n",
        r.timing.own_scene_mean_ms, r.timing.own_scene_max_ms);
    std::printf(
        "sparse-track search at its bound (%d remembered points; slowest in a %.0f m cube): "
        "%.2f ms, within a detection run that finds no cluster\n",
        r.sparse_points, r.sparse_worst_side_m, r.sparse_worst_ms);
  });
}

}  // namespace uavtrack::detect_cli
