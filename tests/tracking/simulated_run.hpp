#pragma once
// A simulated track (tools/horizon) cut to a window, its scans fed to a dual tracker in memory,
// and the figures the tracker tests check: error against the body centre, loss, capture.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "uavtrack/core/dual_tracker.hpp"
#include "uavtrack/core/scan_assembler.hpp"
#include "uavtrack/core/trajectory_error.hpp"
#include "uavtrack/driver/packet_layout.hpp"
#include "uavtrack/horizon/rng.hpp"
#include "uavtrack/horizon/suite.hpp"
#include "uavtrack/horizon/track_simulator.hpp"

namespace uavtrack::tracking_test {

struct SimulatedRun {
  int scans = 0;        // scored scans (from the window's start plus settle_s)
  int tracking = 0;     // ... with a measurement
  int lost = 0;         // ... with the track lost
  int captured = 0;     // ... tracking more than 0.5 m from the truth
  double rmse_m = 0.0;  // over the scored scans with an estimate
  double max_error_m = 0.0;
  Eigen::Vector3d mean_los = Eigen::Vector3d::Zero();  // radial, tangential, vertical mean error
  core::TrackerCounters counters;
};

// Runs `config` over [from_s, to_s) of the track `name` of `suite`, started from the truth
// (position and velocity) at from_s; scores from from_s + settle_s. Datagram loss of the track's
// sensor is applied to blocks of a packet's records.
inline SimulatedRun run_track(const horizon::SuiteSpec& suite, const std::string& name,
                              double from_s, double to_s, const core::DualTrackerConfig& config,
                              double settle_s = 0.3,
                              std::vector<core::TrackState>* trace = nullptr) {
  const auto track = std::find_if(suite.tracks.begin(), suite.tracks.end(),
                                  [&](const horizon::TrackSpec& t) { return t.name == name; });
  REQUIRE(track != suite.tracks.end());
  std::string error;
  const auto scene = horizon::build_scene(suite.scenes.at(track->scene), track->uav, error);
  REQUIRE(scene);
  const driver::DataType type = track->sensor.data_type.value_or(suite.data_type);
  const driver::PacketLayout& layout = driver::layout_of(type);
  horizon::SensorConfig sensor = suite.sensor;
  sensor.record_interval_ns = layout.record_interval_ns;
  sensor.returns = static_cast<int>(layout.returns_per_record);
  horizon::TrackSimulator sim(sensor, *scene, horizon::track_seed(suite.seed, track->name));
  horizon::Rng loss(horizon::track_seed(suite.seed, track->name) ^ 0x5DEECE66DULL);
  const horizon::Body& uav = scene->bodies()[static_cast<std::size_t>(scene->uav())];

  core::DualTracker tracker(config);
  const auto truth_at = [&](double t) { return uav.trajectory.position(t); };
  tracker.start(truth_at(from_s), (truth_at(from_s + 0.05) - truth_at(from_s - 0.05)) / 0.1);

  const std::int64_t interval = sensor.record_interval_ns;
  const auto per_packet = static_cast<std::int64_t>(layout.records_per_packet);
  const std::int64_t k0 = static_cast<std::int64_t>(std::ceil(from_s * 1e9 / interval));
  const std::int64_t k1 = static_cast<std::int64_t>(std::ceil(to_s * 1e9 / interval));
  core::ScanAssembler assembler;  // 10 ms scans by sensor time, as the pipeline cuts them
  SimulatedRun r;
  double sum2 = 0.0;
  int with_estimate = 0;
  const auto step = [&](const core::ScanView& scan) {
    const core::TrackState s = tracker.step(scan);
    if (trace) trace->push_back(s);
    const double t = core::to_seconds(scan.t_ns - sensor.t0_ns);
    if (t < from_s + settle_s) return;
    ++r.scans;
    if (s.status == core::TrackStatus::lost) ++r.lost;
    if (!s.has_estimate) return;
    const Eigen::Vector3d g = truth_at(t);
    const Eigen::Vector3d e = s.position - g;
    sum2 += e.squaredNorm();
    r.max_error_m = std::max(r.max_error_m, e.norm());
    r.mean_los += core::line_of_sight_axes(g) * e;
    ++with_estimate;
    if (s.status == core::TrackStatus::tracking) {
      ++r.tracking;
      if (e.norm() > 0.5) ++r.captured;
    }
  };
  // A packet's records at a time: all of them, or none when its datagram is lost.
  std::vector<core::Point> packet;
  for (std::int64_t k = k0; k < k1; k += per_packet) {
    packet.clear();
    const bool dropped =
        track->sensor.packet_loss > 0.0 && loss.uniform() < track->sensor.packet_loss;
    for (std::int64_t j = k; j < std::min(k1, k + per_packet); ++j) {
      const horizon::Firing f = sim.fire(j);
      packet.push_back(f.point);
      if (sensor.returns > 1) packet.push_back(f.second);
    }
    if (!dropped) assembler.add(packet, step);
  }
  assembler.flush(step);
  r.rmse_m = with_estimate > 0 ? std::sqrt(sum2 / with_estimate) : 1e9;
  if (with_estimate > 0) r.mean_los /= with_estimate;
  r.counters = tracker.counters();
  return r;
}

inline horizon::SuiteSpec load_suite(const std::string& path) {
  horizon::SuiteLoad load = horizon::load_suite_file(path);
  INFO(path);
  for (const auto& e : load.errors) INFO(e);
  REQUIRE(load.suite);
  return std::move(*load.suite);
}

}  // namespace uavtrack::tracking_test
