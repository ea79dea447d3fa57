#include "status_message.hpp"

#include <time.h>

#include <limits>
#include <string_view>

#include "state_message.hpp"
#include "uavtrack/driver/result.hpp"
#include "uavtrack/driver/status_code.hpp"

namespace uavtrack::lcm_io {

namespace {

std::int64_t to_i64(std::uint64_t v) {
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  return static_cast<std::int64_t>(v > kMax ? kMax : v);
}

std::int16_t reason_count(std::size_t n) {
  constexpr auto kMax = static_cast<std::size_t>(std::numeric_limits<std::int16_t>::max());
  return static_cast<std::int16_t>(n > kMax ? kMax : n);
}

void fill_reasons(const std::vector<ReasonCount>& in, std::int16_t& n,
                  std::vector<std::string>& names, std::vector<std::int64_t>& counts) {
  n = reason_count(in.size());
  names.clear();
  counts.clear();
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
    names.push_back(in[i].reason);
    counts.push_back(to_i64(in[i].count));
  }
}

}  // namespace

void fill_from_pipeline(const pipeline::PipelineCounters& c, std::size_t ring_capacity,
                        StatusSnapshot& s) {
  s.packets = c.decoder.packets;
  s.points = c.decoder.points;
  const pipeline::PacketTimelineCounters& time = c.decoder.time;
  s.lost_packets = time.lost;
  s.late_packets = time.late;
  s.clock_restarts = time.restarts;
  s.drops = {{"ring_full", c.ring_drops},
             {"late_points", c.scans.late_points},
             {"duplicate", time.duplicate},
             {"time_ahead", time.future},
             {"time_behind", time.past},
             {"data_type", time.data_type},
             {"time_unconfirmed", time.unconfirmed}};
  s.rejects.clear();
  for (std::size_t i = 0; i < c.decoder.rejected_by_reason.size(); ++i) {
    const std::uint64_t n = c.decoder.rejected_by_reason[i];
    if (n == 0) continue;
    s.rejects.push_back({std::string(driver::to_string(static_cast<driver::DecodeError>(i))), n});
  }
  const std::uint64_t named = [&] {
    std::uint64_t sum = 0;
    for (const auto& r : s.rejects) sum += r.count;
    return sum;
  }();
  if (c.decoder.rejected > named) s.rejects.push_back({"other", c.decoder.rejected - named});
  s.queue_high_water = c.ring_high_water;
  s.queue_capacity = ring_capacity;
  s.scans = c.scans.scans;
  s.scans_rejected = c.tracker.scans_rejected;
  s.track_started_by = c.track_origin;
  s.track_started_ns = c.track_started_t_ns;
  s.detection_runs = c.detection.runs;
  s.detections = c.detection.detections;
  s.gated_out = c.tracker.gated_out;
  s.tracks_started = c.tracker.tracks_started;
  s.tracks_lost = c.tracker.tracks_lost;
  s.tracks_lost_no_points = c.tracker.lost_no_points;
  s.tracks_lost_background = c.tracker.lost_background;
  s.tracks_lost_diverged = c.tracker.lost_diverged;
  s.track_status = c.status;
  if (c.decoder.packets > 0) s.timestamp_type = c.decoder.last_timestamp_type;
}

void fill_from_session(const driver::SessionSnapshot& session, StatusSnapshot& s) {
  s.device_state = static_cast<DeviceState>(session.state);
  if (session.device) {
    s.broadcast_code = session.device->broadcast_code;
    s.device_ip = driver::to_string(session.device->command_endpoint.ip);
  }
  s.status_word = session.status_word;
  s.timestamp_type = session.timestamp_type ? static_cast<int>(*session.timestamp_type) : -1;
  s.packet_rate_hz = session.stats.packet_rate_hz;
  s.point_rate_hz = session.stats.point_rate_hz;
  const driver::SessionStats& st = session.stats;
  s.drops.push_back({"foreign_no_device", st.foreign_no_device});
  s.drops.push_back({"foreign_address", st.foreign_other_address});
  s.drops.push_back({"foreign_port", st.foreign_other_port});
  s.drops.push_back({"foreign_control", st.foreign_control});
  s.foreign_broadcasts = st.foreign_broadcasts;
}

RateMeter::Rates RateMeter::update(std::int64_t now_ns, std::uint64_t packets, std::uint64_t scans,
                                   std::int64_t cpu_ns) {
  Rates r;
  if (started_ && now_ns > last_ns_) {
    const double dt = static_cast<double>(now_ns - last_ns_) * 1e-9;
    if (packets >= last_packets_)
      r.packets_per_s = static_cast<double>(packets - last_packets_) / dt;
    if (scans >= last_scans_) r.scans_per_s = static_cast<double>(scans - last_scans_) / dt;
    if (cpu_ns >= last_cpu_ns_) {
      r.cpu_percent = 100.0 * static_cast<double>(cpu_ns - last_cpu_ns_) * 1e-9 / dt;
    }
  }
  started_ = true;
  last_ns_ = now_ns;
  last_packets_ = packets;
  last_scans_ = scans;
  last_cpu_ns_ = cpu_ns;
  return r;
}

std::int64_t process_cpu_ns() {
  timespec ts{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0) return 0;
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void fill_status_message(const StatusSnapshot& s, std::int64_t sequence,
                         uavtrack::tracker_status_t& out) {
  out.utime = s.wall_time_us;
  out.uptime_ns = s.uptime_ns;
  out.sequence = sequence;

  out.device_state = static_cast<std::int8_t>(s.device_state);
  out.broadcast_code = s.broadcast_code;
  out.device_ip = s.device_ip;
  out.status_word = static_cast<std::int32_t>(s.status_word);
  const driver::StatusCode bits = driver::decode_status_code(s.status_word);
  out.temp_status = static_cast<std::int8_t>(bits.temp_status);
  out.volt_status = static_cast<std::int8_t>(bits.volt_status);
  out.motor_status = static_cast<std::int8_t>(bits.motor_status);
  out.dirty_warn = static_cast<std::int8_t>(bits.dirty_warn);
  out.firmware_err = bits.firmware_err;
  out.pps_status = bits.pps_status;
  out.device_status = bits.device_status;
  out.fan_status = bits.fan_status;
  out.self_heating = bits.self_heating;
  out.ptp_status = bits.ptp_status;
  out.time_sync_status = static_cast<std::int8_t>(bits.time_sync_status);
  out.system_status = static_cast<std::int8_t>(bits.system_status);
  out.timestamp_type = static_cast<std::int8_t>(
      s.timestamp_type < -1 || s.timestamp_type > 127 ? -1 : s.timestamp_type);

  out.packet_rate_hz = s.packet_rate_hz;
  out.point_rate_hz = s.point_rate_hz;
  out.packets = to_i64(s.packets);
  out.points = to_i64(s.points);
  out.lost_packets = to_i64(s.lost_packets);
  fill_reasons(s.drops, out.num_drop_reasons, out.drop_reason, out.drop_count);
  fill_reasons(s.rejects, out.num_reject_reasons, out.reject_reason, out.reject_count);
  out.queue_high_water = to_i64(s.queue_high_water);
  out.queue_capacity = to_i64(s.queue_capacity);

  out.scan_rate_hz = s.scan_rate_hz;
  out.scans = to_i64(s.scans);
  out.scans_rejected = to_i64(s.scans_rejected);
  out.gated_out = to_i64(s.gated_out);
  out.tracks_started = to_i64(s.tracks_started);
  out.tracks_lost = to_i64(s.tracks_lost);
  out.tracks_lost_no_points = to_i64(s.tracks_lost_no_points);
  out.tracks_lost_background = to_i64(s.tracks_lost_background);
  out.tracks_lost_diverged = to_i64(s.tracks_lost_diverged);
  out.track_status = to_lcm_status(s.track_status);
  out.init_mode = static_cast<std::int8_t>(s.init_mode);
  out.track_started_by = static_cast<std::int8_t>(s.track_started_by);
  out.track_started_ns = s.track_started_ns;
  out.detection_runs = to_i64(s.detection_runs);
  out.detections = to_i64(s.detections);

  out.cpu_percent = s.cpu_percent;

  out.commands_accepted = to_i64(s.commands_accepted);
  out.commands_refused = to_i64(s.commands_refused);
  out.last_command = s.last_command;
  out.last_refusal = s.last_refusal;

  out.late_packets = to_i64(s.late_packets);
  out.clock_restarts = to_i64(s.clock_restarts);
  out.foreign_broadcasts = to_i64(s.foreign_broadcasts);
  out.commands_dropped = to_i64(s.commands_dropped);
}

uavtrack::tracker_status_t make_status_message(const StatusSnapshot& s, std::int64_t sequence) {
  uavtrack::tracker_status_t out{};
  fill_status_message(s, sequence, out);
  return out;
}

}  // namespace uavtrack::lcm_io
