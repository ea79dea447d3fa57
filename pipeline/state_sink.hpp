#pragma once
// Where the tracker thread sends each state: files, LCM, summaries.

#include <cstdint>

#include "track_origin.hpp"
#include "uavtrack/core/track_state.hpp"

namespace uavtrack::pipeline {

struct PublishedState {
  core::TrackState state;
  std::uint64_t sequence = 0;
  std::int64_t latency_ns = -1;  // from the datagram that completed the scan to publication
  TrackOrigin origin = TrackOrigin::none;  // what started the current track
  core::TimeNs started_t_ns = 0;           // sensor time of that start
};

class StateSink {
 public:
  virtual ~StateSink() = default;
  virtual void on_state(const PublishedState& s) = 0;
};

}  // namespace uavtrack::pipeline
