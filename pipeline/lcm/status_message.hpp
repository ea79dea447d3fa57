#pragma once
// The daemon's 1 Hz health report as the LCM message tracker_status_t, from a plain snapshot that
// the daemon fills from the pipeline's counters, the device session and the command listener.

#include <cstdint>
#include <string>
#include <uavtrack/tracker_status_t.hpp>
#include <vector>

#include "daemon_config.hpp"
#include "tracking_pipeline.hpp"
#include "uavtrack/core/track_state.hpp"
#include "uavtrack/driver/session_logic.hpp"

namespace uavtrack::lcm_io {

// Same order and values as driver::SessionState and tracker_status_t.DEVICE_*.
enum class DeviceState : std::uint8_t { searching = 0, connecting = 1, streaming = 2, lost = 3 };

// How the next track starts; values of track_command_t.INIT_*.
// The configuration's; its values are those of track_command_t.INIT_* (a test checks).
using config::InitMode;

struct ReasonCount {
  std::string reason;
  std::uint64_t count = 0;
};

struct StatusSnapshot {
  std::int64_t wall_time_us = 0;  // host wall clock, microseconds since 1970
  std::int64_t uptime_ns = 0;     // monotonic time since the daemon started

  // Device session.
  DeviceState device_state = DeviceState::searching;
  std::string broadcast_code;
  std::string device_ip;
  std::uint32_t status_word = 0;  // decoded into the message's status bits
  int timestamp_type = -1;        // of the last data packet; -1 none seen
  double packet_rate_hz = 0.0;
  double point_rate_hz = 0.0;

  // Data path.
  std::uint64_t packets = 0;
  std::uint64_t points = 0;
  std::uint64_t lost_packets = 0;
  std::vector<ReasonCount> drops;    // by reason
  std::vector<ReasonCount> rejects;  // by reason
  std::uint64_t queue_high_water = 0;
  std::uint64_t queue_capacity = 0;

  // Tracker.
  double scan_rate_hz = 0.0;
  std::uint64_t scans = 0;
  std::uint64_t scans_rejected = 0;
  std::uint64_t gated_out = 0;
  std::uint64_t tracks_started = 0;
  std::uint64_t tracks_lost = 0;
  std::uint64_t tracks_lost_no_points = 0;  // by reason (core::EndReason)
  std::uint64_t tracks_lost_background = 0;
  std::uint64_t tracks_lost_diverged = 0;
  core::TrackStatus track_status = core::TrackStatus::waiting;
  InitMode init_mode = InitMode::command;
  pipeline::TrackOrigin track_started_by = pipeline::TrackOrigin::none;  // current track's start
  std::int64_t track_started_ns = 0;  // sensor time of that start
  std::uint64_t detection_runs = 0;
  std::uint64_t detections = 0;

  double cpu_percent = 0.0;

  // Commands.
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_refused = 0;
  std::string last_command;
  std::string last_refusal;

  // Untrusted input.
  std::uint64_t late_packets = 0;
  std::uint64_t clock_restarts = 0;
  std::uint64_t foreign_broadcasts = 0;
  std::uint64_t commands_dropped = 0;
};

// Copies the pipeline's counters into the data-path and tracker fields: packets, points, lost and
// late packets, clock restarts, drops (ring full, late points, duplicates and each timestamp
// reason) and rejects (each decoder reason with a count, by name). Call before fill_from_session.
// Rates, device, CPU and command fields are left alone.
void fill_from_pipeline(const pipeline::PipelineCounters& c, std::size_t ring_capacity,
                        StatusSnapshot& s);
// The device fields (state, code, address, status word, time sync, rates) from the session, its
// foreign datagrams appended to the drops by reason, and the foreign broadcasts.
void fill_from_session(const driver::SessionSnapshot& session, StatusSnapshot& s);

// Rates between two successive reports: packets/s, scans/s and CPU use of the process.
class RateMeter {
 public:
  struct Rates {
    double packets_per_s = 0.0;
    double scans_per_s = 0.0;
    double cpu_percent = 0.0;  // 100 = one core busy
  };
  // now_ns: monotonic time; cpu_ns: CPU time of the process (process_cpu_ns()). The first call
  // only records the starting point and returns zeros.
  Rates update(std::int64_t now_ns, std::uint64_t packets, std::uint64_t scans,
               std::int64_t cpu_ns);

 private:
  bool started_ = false;
  std::int64_t last_ns_ = 0;
  std::uint64_t last_packets_ = 0;
  std::uint64_t last_scans_ = 0;
  std::int64_t last_cpu_ns_ = 0;
};

// CPU time used by the whole process so far (CLOCK_PROCESS_CPUTIME_ID), ns.
std::int64_t process_cpu_ns();

// Fills every field of out from s (the status word decoded into its bits).
void fill_status_message(const StatusSnapshot& s, std::int64_t sequence,
                         uavtrack::tracker_status_t& out);
uavtrack::tracker_status_t make_status_message(const StatusSnapshot& s, std::int64_t sequence);

}  // namespace uavtrack::lcm_io
