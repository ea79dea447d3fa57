#pragma once
// `uavtrack replay`: a recording through the same decoder, ring, scan assembly and tracker thread
// as the live daemon.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tracking_pipeline.hpp"
#include "uavtrack/core/trajectory_error.hpp"
#include "uavtrack/driver/capture_source.hpp"
#include "uavtrack/recording/recorded_source.hpp"

namespace uavtrack::replay {

struct ReplayRequest {
  std::string capture;  // any recording: pcap/pcapng, ROS 1 bag or .lvx (told apart by content)
  std::string topic;    // a bag's LiDAR topic (empty: its only one)
  double speed = 0.0;   // 0: as fast as possible; 1: real time from capture timestamps
  bool loop = false;
  driver::CaptureFilter filter;
  std::optional<Eigen::Vector3d> init;  // start of the track (sensor frame, m)
  std::optional<Eigen::Vector3d> init_velocity;
  std::string out_tum;  // states as TUM, or empty
  std::string out_csv;  // extended CSV, or empty
  std::string out_bag;  // ROS 1 bag of the states (and the truth), or empty
  std::string truth;    // ground truth TUM to compare with, or empty
  // Feed only the point packets from this sensor time on (ns); the truth is scored from it on.
  std::optional<std::int64_t> start_ns;
  // Score the truth from this sensor time on instead (a track started by detection: every packet
  // is fed, the score begins where the UAV can first be seen).
  std::optional<std::int64_t> score_from_ns;
  pipeline::PipelineConfig pipeline;
  bool progress = true;  // progress on stderr (a bar on a terminal, lines otherwise)
  std::vector<pipeline::StateSink*> sinks;  // more sinks (e.g. the daemon's LCM publisher)
};

struct ReplayResult {
  int exit_code = 0;
  std::string error;                // capture damage or an output problem: the file and where
  bool started = false;             // the recording was opened and replayed (up to any damage)
  driver::CaptureCounters capture;  // pcap/pcapng only
  recording::RecordingKind kind = recording::RecordingKind::unknown;
  std::string source_summary;  // what the recording gave: summary lines
  pipeline::PipelineCounters pipeline;
  double capture_seconds = 0.0;
  double wall_seconds = 0.0;
  std::uint64_t states = 0;
  std::uint64_t tum_lines = 0;
  std::uint64_t bag_states = 0;  // states written to out_bag
  std::string timeline;
  std::optional<core::TrackError> error_vs_truth;
  core::ErrorRule rule;
};

// Runs one replay (all passes when looping) and returns what a summary needs.
ReplayResult run_replay(const ReplayRequest& request);
// The end-of-replay summary as printed by the command.
std::string format_summary(const ReplayRequest& request, const ReplayResult& r);
// "max", or a positive factor of real time.
std::optional<double> parse_speed(const std::string& text);
std::optional<Eigen::Vector3d> parse_xyz(const std::string& text);

}  // namespace uavtrack::replay
