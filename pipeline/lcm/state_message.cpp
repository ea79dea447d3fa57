#include "state_message.hpp"

namespace uavtrack::lcm_io {

std::int8_t to_lcm_status(core::TrackStatus status) {
  switch (status) {
    case core::TrackStatus::waiting:
      return uavtrack::track_state_t::STATUS_WAITING;
    case core::TrackStatus::tracking:
      return uavtrack::track_state_t::STATUS_TRACKING;
    case core::TrackStatus::coasting:
      return uavtrack::track_state_t::STATUS_COASTING;
    case core::TrackStatus::lost:
      return uavtrack::track_state_t::STATUS_LOST;
  }
  return uavtrack::track_state_t::STATUS_WAITING;
}

namespace {

void fill_estimator(const core::EstimatorReport& r, uavtrack::estimator_report_t& out) {
  out.active = r.active;
  out.measured = r.measured;
  out.gated_out = r.gated_out;
  out.window_scans = r.window_scans;
  out.points = r.points;
  out.nis = r.nis;
}

// Floor division, so that times before the epoch round the same way as after it.
std::int64_t ns_to_us(std::int64_t ns) {
  std::int64_t us = ns / 1000;
  if (ns % 1000 < 0) --us;
  return us;
}

}  // namespace

void fill_state_message(const pipeline::PublishedState& s, uavtrack::track_state_t& out) {
  const core::TrackState& t = s.state;
  out.utime = ns_to_us(t.t_ns);
  out.t_ns = t.t_ns;
  out.sequence = static_cast<std::int64_t>(s.sequence);
  out.scan_index = static_cast<std::int64_t>(t.scan_index);
  out.status = to_lcm_status(t.status);
  out.scan_rejected = t.scan_rejected;
  out.has_estimate = t.has_estimate;
  for (int i = 0; i < 3; ++i) {
    out.position[i] = t.position[i];
    out.velocity[i] = t.velocity[i];
  }
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) out.covariance[r][c] = t.covariance(r, c);
  }
  out.speed_mps = t.speed_mps;
  out.has_heading = t.has_heading;
  out.heading_rad = t.has_heading ? t.heading_rad : 0.0;
  out.turn_rate_radps = t.has_heading ? t.turn_rate_radps : 0.0;
  out.omega = t.omega;
  fill_estimator(t.ast, out.ast);
  fill_estimator(t.adt, out.adt);
  out.latency_ns = s.latency_ns;
}

uavtrack::track_state_t make_state_message(const pipeline::PublishedState& s) {
  uavtrack::track_state_t out{};
  fill_state_message(s, out);
  return out;
}

}  // namespace uavtrack::lcm_io
