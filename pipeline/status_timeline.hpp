#pragma once
// A sink that keeps the track's status over time as intervals, and the estimates for evaluation.

#include <string>
#include <vector>

#include "state_sink.hpp"
#include "uavtrack/core/trajectory_error.hpp"

namespace uavtrack::pipeline {

class StatusTimeline final : public StateSink {
 public:
  struct Interval {
    core::TrackStatus status;
    core::TimeNs from_ns, to_ns;
    std::uint64_t scans;
  };
  explicit StatusTimeline(bool keep_estimates = false) : keep_(keep_estimates) {}
  void on_state(const PublishedState& s) override;

  const std::vector<Interval>& intervals() const { return intervals_; }
  const std::vector<core::TimedPosition>& estimates() const { return estimates_; }
  std::uint64_t scans_with(core::TrackStatus s) const;
  std::uint64_t scans() const { return scans_; }
  // "0.00-3.21 s tracking (321 scans); ..." with times relative to the first scan.
  std::string describe() const;

 private:
  bool keep_;
  std::vector<Interval> intervals_;
  std::vector<core::TimedPosition> estimates_;
  std::uint64_t scans_ = 0;
};

}  // namespace uavtrack::pipeline
