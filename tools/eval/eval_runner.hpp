#pragma once
// Runs every method over every capture, each run a `uavtrack replay` of the capture (the same
// decoder, ring, scan assembly and tracker thread), on a small pool of worker threads.

#include <set>
#include <string>
#include <vector>

#include "eval_capture.hpp"
#include "eval_results.hpp"
#include "tracking_pipeline.hpp"

namespace uavtrack::eval {

struct EvalRequest {
  std::vector<EvalCapture> captures;
  std::vector<std::string> methods;
  pipeline::PipelineConfig base;  // tracker parameters every method starts from, and the scan cut
  driver::CaptureFilter filter;
  unsigned jobs = 0;                     // 0: one per core
  std::set<std::string> keep_estimates;  // methods whose estimates are kept (for the plots)
  // Every run starts its track by detection (no start position) from the recording's first scan;
  // the score still begins at the known start (where the UAV is first visible).
  bool start_by_detection = false;
  std::string states_dir;  // non-empty: every run's states as DIR/TRACK.METHOD.csv (replay --csv)
  bool progress = true;
};

struct EvalRun {
  EvalResults results;
  std::vector<std::string> errors;   // a capture that could not be read, a damaged capture
  std::vector<std::string> skipped;  // captures whose truth has no pose (no UAV)
  double wall_seconds = 0.0;
  unsigned jobs = 0;
  std::size_t replays = 0;
};

EvalRun run_eval(const EvalRequest& request);

}  // namespace uavtrack::eval
