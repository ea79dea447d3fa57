#pragma once
// `uavtrack-bench detect`: the cost of one detection run (range image of the integrated scans and
// the detector) on a capture, or on the synthetic stream when no capture is given.

#include <string>

#include "detection_timing.hpp"

namespace CLI {
class App;
}

namespace uavtrack::detect_cli {

struct DetectBenchResult {
  pipeline::DetectionTiming timing;  // runs, points per image, mean, max, of which the image
  // The sparse-track search at its bound: max_points remembered points in the cube (of three
  // sizes) where it is slowest, mean of 10 searches.
  int sparse_points = 0;
  double sparse_worst_ms = 0.0;
  double sparse_worst_side_m = 0.0;
  std::string error;
};

DetectBenchResult bench_detect(const std::string& capture, int runs);
void add_detect_bench(CLI::App& bench);

}  // namespace uavtrack::detect_cli
