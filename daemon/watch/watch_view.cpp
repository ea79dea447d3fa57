#include "watch_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace uavtrack::watch {

using uavtrack::track_state_t;
using uavtrack::tracker_status_t;

const char* track_status_name(std::int8_t status) {
  switch (status) {
    case track_state_t::STATUS_WAITING:
      return "waiting";
    case track_state_t::STATUS_TRACKING:
      return "tracking";
    case track_state_t::STATUS_COASTING:
      return "coasting";
    case track_state_t::STATUS_LOST:
      return "lost";
    default:
      return "unknown";
  }
}

const char* device_state_name(std::int8_t state) {
  switch (state) {
    case tracker_status_t::DEVICE_SEARCHING:
      return "searching";
    case tracker_status_t::DEVICE_CONNECTING:
      return "connecting";
    case tracker_status_t::DEVICE_STREAMING:
      return "streaming";
    case tracker_status_t::DEVICE_LOST:
      return "lost";
    default:
      return "unknown";
  }
}

void WatchView::on_state(const track_state_t& s) {
  last_state_ = s;
  ++states_;
  ++states_total_;
  if (s.status == track_state_t::STATUS_TRACKING) ++tracking_;
  max_latency_ns_ = std::max(max_latency_ns_, s.latency_ns);
}

void WatchView::on_status(const tracker_status_t& s) {
  last_status_ = s;
  status_new_ = true;
  ++statuses_total_;
}

namespace {

void append(std::string& line, const char* format, auto... values) {
  char text[192];
  std::snprintf(text, sizeof text, format, values...);
  line += text;
}

// The 3D position's standard deviation: sqrt of the trace of its covariance block.
double position_sigma(const track_state_t& s) {
  return std::sqrt(std::max(0.0, s.covariance[0][0] + s.covariance[1][1] + s.covariance[2][2]));
}

}  // namespace

std::string WatchView::take_line(double elapsed_s, double period_s) {
  std::string line;
  append(line, "%6.1f s  ", elapsed_s);
  if (!last_state_) {
    line += "no state yet";
  } else {
    const track_state_t& s = *last_state_;
    append(line, "%-8s", track_status_name(s.status));
    if (s.has_estimate) {
      append(line, " at (%.2f, %.2f, %.2f) m, %.1f m/s, +-%.2f m", s.position[0], s.position[1],
             s.position[2], s.speed_mps, position_sigma(s));
    }
    append(line, " | %.0f states/s", static_cast<double>(states_) / period_s);
    if (states_ > 0) {
      append(line, ", %llu tracking", static_cast<unsigned long long>(tracking_));
      if (max_latency_ns_ >= 0)
        append(line, ", latency max %.1f ms", static_cast<double>(max_latency_ns_) * 1e-6);
    }
  }
  if (last_status_) {
    const tracker_status_t& t = *last_status_;
    append(line,
           " | device %s, %.0f packets/s, %lld lost, tracks %lld started %lld lost, cpu %.1f%%",
           device_state_name(t.device_state), t.packet_rate_hz,
           static_cast<long long>(t.lost_packets), static_cast<long long>(t.tracks_started),
           static_cast<long long>(t.tracks_lost), t.cpu_percent);
    if (!status_new_) line += " (no new status)";
  } else {
    line += " | no status yet";
  }
  if (undecodable_ > 0)
    append(line, " | %llu undecodable", static_cast<unsigned long long>(undecodable_));
  states_ = 0;
  tracking_ = 0;
  max_latency_ns_ = -1;
  undecodable_ = 0;
  status_new_ = false;
  return line;
}

}  // namespace uavtrack::watch
