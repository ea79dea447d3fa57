#pragma once
// The pipeline as `uavtrack run` builds it from the daemon's configuration, without the detection
// stage (each caller sets that): the benchmark of the live path builds the same.

#include "daemon_config.hpp"
#include "tracking_pipeline.hpp"

namespace uavtrack::config {

inline pipeline::PipelineConfig live_pipeline_config(const DaemonConfig& c) {
  pipeline::PipelineConfig pc;
  pc.tracker = tracker_config(c);
  pc.tracker.scene.clear_ahead = true;  // making room in the scene stalls no state
  pc.tracker.index_on_push = true;      // nor does the start of a track
  pc.scan = c.scan;
  pc.ring_blocks = c.ring_blocks;
  pc.wait_when_full = false;  // a full ring drops and counts, never blocks the socket
  return pc;
}

}  // namespace uavtrack::config
