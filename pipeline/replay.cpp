#include "replay.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <thread>

#include "bag_state_writer.hpp"
#include "datagram_decoder.hpp"
#include "status_timeline.hpp"
#include "trajectory_files.hpp"
#include "tum_reader.hpp"

namespace uavtrack::replay {

std::optional<double> parse_speed(const std::string& text) {
  if (text == "max") return 0.0;
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && v > 0.0 && v <= 1e6) return v;
  } catch (...) {
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> parse_xyz(const std::string& text) {
  Eigen::Vector3d v;
  char c1 = 0, c2 = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lf %c %lf %c %lf %c", &v.x(), &c1, &v.y(), &c2, &v.z(), &extra) ==
          5 &&
      c1 == ',' && c2 == ',' && v.allFinite())
    return v;
  return std::nullopt;
}

namespace {

class Progress {
 public:
  explicit Progress(bool enabled)
      : enabled_(enabled),
        tty_(isatty(STDERR_FILENO) == 1),
        last_(std::chrono::steady_clock::now()) {}
  void update(double fraction, double elapsed_s) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(tty_ ? 200 : 2000)) return;
    last_ = now;
    const double eta = fraction > 0.01 ? elapsed_s * (1.0 - fraction) / fraction : 0.0;
    if (tty_) {
      const int width = 30, full = static_cast<int>(fraction * width);
      std::fprintf(stderr, "\r[%.*s%*s] %3.0f%%  ETA %4.0f s ", full,
                   "##############################", width - full, "", 100.0 * fraction, eta);
    } else {
      std::fprintf(stderr, "replay: %.0f%% read, ETA %.0f s\n", 100.0 * fraction, eta);
    }
    drew_ = true;
  }
  ~Progress() {
    if (drew_ && tty_) std::fprintf(stderr, "\r%60s\r", "");
  }

 private:
  bool enabled_, tty_, drew_ = false;
  std::chrono::steady_clock::time_point last_;  // the first line comes after one period
};

}  // namespace

namespace {
ReplayResult failure(int code, const std::string& error) {
  ReplayResult r;
  r.exit_code = code;
  r.error = error;
  return r;
}
}  // namespace

namespace {
// The truth from start_ns on (all of it without a start).
std::vector<core::TimedPosition> scored_truth(const std::vector<core::TimedPosition>& truth,
                                              std::optional<std::int64_t> start_ns) {
  if (!start_ns) return truth;
  std::vector<core::TimedPosition> out;
  for (const auto& p : truth)
    if (p.t_ns >= *start_ns) out.push_back(p);
  return out;
}
}  // namespace

ReplayResult run_replay(const ReplayRequest& q) {
  ReplayResult r;
  std::optional<pipeline::OutputFile> tum_file, csv_file;
  std::optional<pipeline::TumWriter> tum;
  std::optional<pipeline::CsvWriter> csv;
  pipeline::StatusTimeline timeline(!q.truth.empty());
  std::vector<pipeline::StateSink*> sinks{&timeline};
  sinks.insert(sinks.end(), q.sinks.begin(), q.sinks.end());
  if (!q.out_tum.empty()) {
    tum_file.emplace(q.out_tum);
    if (!tum_file->ok()) return failure(2, tum_file->error());
    tum.emplace(tum_file->get());
    sinks.push_back(&*tum);
  }
  if (!q.out_csv.empty()) {
    csv_file.emplace(q.out_csv);
    if (!csv_file->ok()) return failure(2, csv_file->error());
    csv.emplace(csv_file->get());
    sinks.push_back(&*csv);
  }
  pipeline::TumTrajectory truth;
  if (!q.truth.empty()) {
    truth = pipeline::read_tum(q.truth);
    if (!truth.error.empty()) return failure(2, truth.error);
  }
  std::optional<pipeline::BagStateWriter> bag;
  if (!q.out_bag.empty()) {
    bag.emplace(q.out_bag);
    if (!bag->ok()) return failure(2, bag->error());
    sinks.push_back(&*bag);
  }

  pipeline::PipelineConfig pc = q.pipeline;
  pc.wait_when_full = true;  // the same states at any speed
  pc.ring_blocks = 512;      // waiting for room, replay needs no burst reserve
  const auto wall_start = std::chrono::steady_clock::now();
  Progress progress(q.progress);
  do {
    recording::OpenedRecording opened =
        recording::open_recording(q.capture, recording::RecordingOptions{q.filter, q.topic});
    if (!opened.source) return failure(opened.bad_recording ? 3 : 2, opened.error);
    recording::RecordedSource& source = *opened.source;
    r.started = true;
    pipeline::TrackingPipeline pipe(pc, sinks);
    if (q.init)
      pipe.command_start(*q.init, q.init_velocity.value_or(Eigen::Vector3d::Zero()),
                         pipeline::TrackOrigin::position);
    pipe.start();
    recording::RecordedItem item;
    std::int64_t first_ns = -1, last_ns = 0;
    const auto pass_start = std::chrono::steady_clock::now();
    pipeline::DatagramDecoder start_decoder;
    pipeline::PointBlock start_block;
    bool reached_start = !q.start_ns;
    while (source.next(item)) {
      std::span<const core::Point> points = item.points;
      if (!reached_start) {
        // Data before the start (or not decodable as points) is left out until it is reached.
        if (item.kind == recording::RecordedItem::Kind::datagram) {
          if (!start_decoder.decode(item.datagram, start_block) || start_block.count == 0 ||
              start_block.points[0].t_ns < *q.start_ns)
            continue;
        } else {
          const auto from = std::find_if(points.begin(), points.end(), [&](const core::Point& p) {
            return p.t_ns >= *q.start_ns;
          });
          if (from == points.end()) continue;
          points = points.subspan(static_cast<std::size_t>(from - points.begin()));
        }
        reached_start = true;
      }
      if (first_ns < 0) first_ns = item.record_ns;
      last_ns = item.record_ns;
      if (q.speed > 0.0) {
        const auto due =
            pass_start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                             static_cast<double>(item.record_ns - first_ns) / q.speed));
        std::this_thread::sleep_until(due);
      }
      if (item.kind == recording::RecordedItem::Kind::datagram)
        pipe.push_datagram(item.datagram, 0);
      else
        pipe.push_points(points, 0);
      progress.update(
          source.progress(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    }
    pipe.finish();
    if (const auto* c = source.capture_counters()) r.capture = *c;
    r.source_summary = source.describe();
    r.kind = source.kind();
    r.pipeline = pipe.counters();
    r.capture_seconds += first_ns < 0 ? 0.0 : core::to_seconds(last_ns - first_ns);
    if (!source.error().empty()) {
      // Everything before the damage has been processed; say where it stopped.
      r.exit_code = 3;
      r.error = source.error();
      break;
    }
  } while (q.loop);
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (bag) {
    if (!truth.poses.empty())
      bag->write_truth(scored_truth(truth.poses, q.score_from_ns ? q.score_from_ns : q.start_ns));
    if (!bag->close() && r.exit_code == 0) {
      r.exit_code = 2;
      r.error = bag->error();
    }
    r.bag_states = bag->states();
  }
  r.states = timeline.scans();
  r.tum_lines = tum ? tum->lines() : 0;
  r.timeline = timeline.describe();
  if (!q.truth.empty())
    r.error_vs_truth = core::evaluate(
        timeline.estimates(),
        scored_truth(truth.poses, q.score_from_ns ? q.score_from_ns : q.start_ns), r.rule);
  return r;
}

std::string format_summary(const ReplayRequest& q, const ReplayResult& r) {
  std::ostringstream o;
  const auto& p = r.pipeline;
  o << "recording " << q.capture << " (" << recording::to_string(r.kind) << ")\n";
  o << r.source_summary;
  if (r.kind != recording::RecordingKind::ros1_bag) {  // a bag's points come without packets
    o << "packets   " << p.decoder.packets << " point packets (" << p.decoder.points << " points), "
      << p.decoder.imu_packets << " IMU, " << p.decoder.rejected << " rejected";
    if (p.decoder.rejected > 0) {
      o << " (";
      bool first = true;
      for (std::size_t i = 0; i < pipeline::kDecodeErrorCount; ++i) {
        if (p.decoder.rejected_by_reason[i] == 0) continue;
        o << (first ? "" : ", ") << driver::to_string(static_cast<driver::DecodeError>(i)) << " "
          << p.decoder.rejected_by_reason[i];
        first = false;
      }
      o << ")";
    }
    o << "\n";
    o << "gaps      " << p.decoder.gaps << " in sensor time (" << p.decoder.lost_packets_estimate
      << " packets lost)\n";
    const auto& t = p.decoder.time;
    o << "times     " << t.late << " late, " << t.duplicate << " duplicate, " << t.future
      << " too far ahead, " << t.past << " too far behind, " << t.data_type << " of another type, "
      << t.unconfirmed << " before the stream's clock was confirmed, " << t.restarts
      << " clock restarts\n";
  }
  o << "points    " << p.tracker.points.accepted << " near the track (indexed), "
    << p.tracker.points.outside_region << " elsewhere, " << p.tracker.points.static_scene
    << " on the static scene, " << p.tracker.points.no_return << " no-return, "
    << p.tracker.points.non_finite << " non-finite, " << p.scans.late_points << " late\n";
  o << "scans     " << p.scans.scans << " (" << p.scans.empty_scans << " empty), " << r.states
    << " states";
  if (!q.out_tum.empty()) o << ", " << r.tum_lines << " lines to " << q.out_tum;
  if (!q.out_bag.empty()) o << ", " << r.bag_states << " to " << q.out_bag;
  o << "\n";
  o << "status    " << r.timeline << "\n";
  char buf[200];
  std::snprintf(buf, sizeof buf, "speed     %.1f s of capture in %.2f s (%.0fx real time)\n",
                r.capture_seconds, r.wall_seconds,
                r.wall_seconds > 0 ? r.capture_seconds / r.wall_seconds : 0.0);
  o << buf;
  if (r.error_vs_truth) {
    const auto& e = *r.error_vs_truth;
    if (e.not_available()) {
      std::snprintf(buf, sizeof buf,
                    "error     RMSE N/A (%s; RMSE %.3f m, max %.3f m, completeness %.0f%%)\n",
                    e.diverged ? "diverged" : "incomplete", e.rmse_m, e.max_error_m,
                    100.0 * e.completeness);
    } else {
      std::snprintf(buf, sizeof buf,
                    "error     RMSE %.3f m against %s (max %.3f m, completeness %.0f%%)\n",
                    e.rmse_m, q.truth.c_str(), e.max_error_m, 100.0 * e.completeness);
    }
    o << buf << "          " << core::describe(r.rule) << "\n";
  }
  if (!r.error.empty()) o << "stopped   " << r.error << "\n";
  return o.str();
}

}  // namespace uavtrack::replay
