#pragma once
// `uavtrack-bench detect`: the cost of one detection run (range image of the integrated scans and
// the detector) on a capture, or on the synthetic stream when no capture is given.

#include <string>

namespace CLI {
class App;
}

namespace uavtrack::detect_cli {

struct DetectBenchResult {
  int runs = 0;
  int points_per_image = 0;
  double mean_ms = 0.0;
  double max_ms = 0.0;
  double image_mean_ms = 0.0;  // of which the range image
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
