#pragma once
// A thread of its own for detection runs, so that the tracker thread publishes every scan's state
// on time while the detector works. The tracker thread launches a run and collects its answer a
// fixed number of scans later (DetectionStageConfig::handoff_scans), waiting for it if needed:
// the answer is taken at the same scan live and in replay, at any speed.

#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "detection_stage.hpp"

namespace uavtrack::pipeline {

class DetectionWorker {
 public:
  explicit DetectionWorker(DetectionStage& stage);
  ~DetectionWorker();
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Starts stage.detect(t_ns) on the worker thread. Only when no run is in flight.
  void launch(core::TimeNs t_ns);
  bool in_flight() const { return in_flight_; }
  // Waits for the run launched and returns its answer.
  std::optional<detect::Detection> collect();

 private:
  void loop();

  DetectionStage& stage_;
  std::mutex m_;
  std::condition_variable cv_;
  bool job_ = false;   // a run waits for the worker
  bool done_ = false;  // its answer waits for collect()
  bool quit_ = false;
  bool lifted_ = false;     // collect() raised the run in flight to the normal class
  bool in_flight_ = false;  // tracker thread's view: launched and not collected
  core::TimeNs t_ns_ = 0;
  std::optional<detect::Detection> answer_;
  std::thread thread_;
};

}  // namespace uavtrack::pipeline
