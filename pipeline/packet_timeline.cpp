#include "packet_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uavtrack/core/saturated_time.hpp"

namespace uavtrack::pipeline {

namespace {

using core::TimeNs;

TimeNs difference(TimeNs a, TimeNs b) { return core::saturated_difference(a, b); }
TimeNs sum(TimeNs a, TimeNs b) { return core::saturated_sum(a, b); }

// Packets a jump of `gap` ahead of the expected time stands for (gap > half a packet).
std::uint64_t slots(TimeNs gap, TimeNs nominal) {
  const double n = std::round(static_cast<double>(gap) / static_cast<double>(nominal));
  return n < 1.0 ? 1 : static_cast<std::uint64_t>(std::min(n, 1e12));
}

bool within(TimeNs a, TimeNs b, TimeNs tolerance) {
  const TimeNs d = difference(a, b);
  return d >= -tolerance && d <= tolerance;
}

std::size_t reason_index(TimeVerdict reason) {
  switch (reason) {
    case TimeVerdict::future:
      return 0;
    case TimeVerdict::past:
      return 1;
    default:
      return 2;
  }
}

}  // namespace

PacketTimeline::PacketTimeline(const PacketTimelineConfig& config) : c_(config) {
  c_.confirm_packets = std::max(1, c_.confirm_packets);
}

TimeVerdict PacketTimeline::judge(driver::DataType type, TimeNs t_ns, std::size_t record_count) {
  const driver::PacketLayout& layout = driver::layout_of(type);
  const TimeNs nominal = layout.record_interval_ns * static_cast<TimeNs>(layout.records_per_packet);
  const TimeNs end = sum(t_ns, layout.record_interval_ns * static_cast<TimeNs>(record_count));
  if (nominal <= 0) {  // IMU packets have a stream of their own
    ++counters_.data_type;
    return TimeVerdict::data_type;
  }
  if (!has_stream_) return outlier(TimeVerdict::unconfirmed, type, t_ns, end, nominal);
  if (type != type_) return outlier(TimeVerdict::data_type, type, t_ns, end, nominal);

  const TimeNs tolerance = nominal_ / 2;
  const TimeNs ahead = difference(t_ns, expected_);
  if (ahead >= -tolerance && ahead <= tolerance) return accept_in_sequence(t_ns, end, 0);
  if (ahead > tolerance) {
    if (ahead > c_.loss_gap_ns) return outlier(TimeVerdict::future, type, t_ns, end, nominal);
    const std::uint64_t n = slots(ahead, nominal_);
    for (std::uint64_t i = 0; i < n; ++i) {
      if (missing_count_ == kRing) {  // the oldest slot can no longer be filled: it stays lost
        std::copy(missing_.begin() + 1, missing_.end(), missing_.begin());
        --missing_count_;
      }
      missing_[missing_count_++] = sum(expected_, static_cast<TimeNs>(i) * nominal_);
    }
    ++counters_.gaps;
    return accept_in_sequence(t_ns, end, n);
  }
  // Behind the stream: a duplicate, a late packet, or an outlier.
  for (std::size_t i = 0; i < recent_count_; ++i) {
    if (within(t_ns, recent_[i], tolerance)) {
      ++counters_.duplicate;
      return TimeVerdict::duplicate;
    }
  }
  if (ahead < -c_.late_window_ns) return outlier(TimeVerdict::past, type, t_ns, end, nominal);
  for (std::size_t i = 0; i < missing_count_; ++i) {
    if (within(t_ns, missing_[i], tolerance)) {
      std::copy(missing_.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                missing_.begin() + static_cast<std::ptrdiff_t>(missing_count_),
                missing_.begin() + static_cast<std::ptrdiff_t>(i));
      --missing_count_;
      if (counters_.lost > 0) --counters_.lost;
      break;
    }
  }
  remember(t_ns);
  ++counters_.late;
  return TimeVerdict::late;
}

TimeVerdict PacketTimeline::accept_in_sequence(TimeNs t, TimeNs end, std::uint64_t missing) {
  // A refused datagram since the last packet most likely stood in one of the missing slots.
  const std::uint64_t arrived_refused = std::min(missing, refused_since_accept_);
  counters_.lost += missing - arrived_refused;
  refused_since_accept_ = 0;
  candidate_.active = false;  // the stream goes on: a new timeline must start over
  expected_ = end;
  remember(t);
  ++counters_.in_sequence;
  return TimeVerdict::in_sequence;
}

TimeVerdict PacketTimeline::outlier(TimeVerdict reason, driver::DataType type, TimeNs t, TimeNs end,
                                    TimeNs nominal) {
  Candidate& c = candidate_;
  if (c.active && c.type == type && within(t, c.newest, nominal / 2)) {
    ++counters_.duplicate;  // of the candidate's newest packet: no reason to start over
    return TimeVerdict::duplicate;
  }
  bool chained = false;
  if (c.active && c.type == type) {
    const TimeNs ahead = difference(t, c.expected);
    chained = ahead >= -nominal / 2 && ahead <= c_.loss_gap_ns;
    if (chained && ahead > nominal / 2) c.missing += slots(ahead, nominal);
  }
  if (!chained) {
    c = Candidate{};
    c.active = true;
    c.type = type;
    c.jump_ns = has_stream_ && type == type_ ? difference(t, expected_) : 0;
  }
  c.newest = t;
  c.expected = end;
  ++c.packets;

  if (c.packets >= c_.confirm_packets) {
    // A new timeline: what its earlier packets were dropped for was not their fault.
    for (const TimeVerdict r : {TimeVerdict::future, TimeVerdict::past, TimeVerdict::data_type}) {
      const std::uint64_t n = c.dropped[reason_index(r)];
      reason_counter(r) -= n;
      counters_.unconfirmed += n;
    }
    if (has_stream_) {
      ++counters_.restarts;
      // The same clock after a silence: the packets it did not send are lost.
      if (c.jump_ns > 0 && c.jump_ns <= c_.silence_limit_ns)
        counters_.lost += slots(c.jump_ns, nominal_);
    }
    counters_.lost += c.missing;
    has_stream_ = true;
    type_ = type;
    nominal_ = nominal;
    recent_count_ = 0;
    missing_count_ = 0;
    refused_since_accept_ = 0;
    c.active = false;
    expected_ = end;
    remember(t);
    ++counters_.in_sequence;
    return TimeVerdict::in_sequence;
  }
  if (reason != TimeVerdict::unconfirmed) {
    ++c.dropped[reason_index(reason)];
    ++refused_since_accept_;  // a corrupted time may have stood in a slot
  }
  ++reason_counter(reason);
  return reason;
}

void PacketTimeline::remember(TimeNs t) {
  recent_[recent_next_] = t;
  recent_next_ = (recent_next_ + 1) % kRing;
  recent_count_ = std::min(recent_count_ + 1, kRing);
}

std::uint64_t& PacketTimeline::reason_counter(TimeVerdict reason) {
  switch (reason) {
    case TimeVerdict::future:
      return counters_.future;
    case TimeVerdict::past:
      return counters_.past;
    case TimeVerdict::data_type:
      return counters_.data_type;
    case TimeVerdict::duplicate:
      return counters_.duplicate;
    default:
      return counters_.unconfirmed;
  }
}

}  // namespace uavtrack::pipeline
