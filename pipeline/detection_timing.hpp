#pragma once
// The cost of one detection run (range image of the integrated scans and the detector), timed
// over recorded scans: `uavtrack detect --suite --markdown` and `uavtrack-bench detect` print it.

#include <string>
#include <vector>

#include "uavtrack/core/point.hpp"

namespace uavtrack::pipeline {

// A run as the pipeline makes it: the detector reads the tracker's static scene, taught on the
// tracker thread (outside the run). The own-scene figures: the detector teaches a scene of its own
// within each run, as `uavtrack detect` makes it.
struct DetectionTiming {
  int runs = 0;
  int points_per_image = 0;
  double mean_ms = 0.0;
  double max_ms = 0.0;
  double own_scene_mean_ms = 0.0;
  double own_scene_max_ms = 0.0;
  // The range image of a run's scans built alone, every point projected (a run projects only the
  // scans no earlier run has), and the same with its pixels (what an image detector reads).
  double image_mean_ms = 0.0;
  double pixels_mean_ms = 0.0;
};

// Runs the default detection stage on every scan (scans[i] at times[i]) and times up to `runs`
// runs (one every DetectionStageConfig::every_scans scans), from the first scan with a whole window
// of scans behind it: runs need integrate_scans + runs * every_scans scans.
DetectionTiming time_detection_runs(const std::vector<std::vector<core::Point>>& scans,
                                    const std::vector<core::TimeNs>& times, int runs);

// The same over the first scans of a recording; error set when it cannot be read.
DetectionTiming time_detection_on_recording(const std::string& path, int runs, std::string& error);

}  // namespace uavtrack::pipeline
