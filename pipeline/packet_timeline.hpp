#pragma once
// The sensor clock of one point-packet stream, checked packet by packet before anything uses a
// packet's time. Livox SDK v1 data packets carry neither a checksum nor a sequence number: one bad
// timestamp (a corrupted byte, a stray sender on the device's address) would otherwise end the
// track, stamp states far in the future and count billions of lost packets.
//
// A packet continues the stream when its time is the end of the previous packet's records (within
// half a packet), or lies after a gap of at most loss_gap_ns: the packets in between are lost,
// unless a late one fills its slot or a refused datagram stood in it. A packet up to
// late_window_ns behind the stream is late (kept, it fills a slot) or a duplicate (dropped).
// Anything else, and a packet of another data type, is an outlier: dropped, counted by reason,
// and the start of a candidate timeline. confirm_packets packets consistent with each other, with
// none of the stream's in between, make the candidate the stream's (a device reboot, a PTP step,
// a new return mode); one packet never does. The first packets of a stream are confirmed the same
// way.
//
// Sans-IO: no clock is read, so the same packets get the same verdicts live and in replay.

#include <array>
#include <cstddef>
#include <cstdint>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/packet_layout.hpp"

namespace uavtrack::pipeline {

struct PacketTimelineConfig {
  int confirm_packets = 4;                        // consistent packets that make a new timeline
  core::TimeNs loss_gap_ns = 10'000'000;          // a jump ahead up to this: lost packets
  core::TimeNs late_window_ns = 10'000'000;       // a packet this far behind: late, not wrong
  core::TimeNs silence_limit_ns = 1'000'000'000;  // a confirmed jump ahead up to this: a silence
};

enum class TimeVerdict : std::uint8_t {
  in_sequence,  // accepted: where the stream expected it, or after a gap
  late,         // accepted: behind newer packets
  duplicate,    // dropped: the time of a packet already accepted
  future,       // dropped: further ahead than loss_gap_ns
  past,         // dropped: further behind than late_window_ns
  data_type,    // dropped: another data type than the stream's
  unconfirmed,  // dropped: on a new timeline not yet confirmed (the stream's start)
};
constexpr bool is_accepted(TimeVerdict v) {
  return v == TimeVerdict::in_sequence || v == TimeVerdict::late;
}

struct PacketTimelineCounters {
  std::uint64_t in_sequence = 0;
  std::uint64_t late = 0;  // accepted behind newer packets
  std::uint64_t gaps = 0;  // jumps ahead of one packet or more
  std::uint64_t lost = 0;  // slots of those gaps (and of confirmed silences) nothing filled
  std::uint64_t duplicate = 0;
  std::uint64_t future = 0;  // outliers by reason, as verdicts; when a candidate is confirmed its
  std::uint64_t past = 0;    // packets move from their reason to unconfirmed
  std::uint64_t data_type = 0;
  std::uint64_t unconfirmed = 0;
  std::uint64_t restarts = 0;  // new timelines confirmed after the first
  std::uint64_t accepted() const { return in_sequence + late; }
  std::uint64_t dropped() const { return duplicate + future + past + data_type + unconfirmed; }
};

class PacketTimeline {
 public:
  explicit PacketTimeline(const PacketTimelineConfig& config = {});

  // The verdict on a point packet of `type` whose first record is at t_ns, with record_count
  // records.
  TimeVerdict judge(driver::DataType type, core::TimeNs t_ns, std::size_t record_count);
  // A datagram from the device that could not be decoded: it may have stood in a slot that a
  // later gap would count as lost.
  void note_refused() { ++refused_since_accept_; }

  const PacketTimelineCounters& counters() const { return counters_; }

 private:
  static constexpr std::size_t kRing = 64;
  static constexpr std::size_t kReasons = 3;  // future, past, data_type
  struct Candidate {
    bool active = false;
    driver::DataType type = driver::DataType::extended_cartesian;
    core::TimeNs newest = 0;    // its newest packet's time
    core::TimeNs expected = 0;  // end of its newest packet's records
    core::TimeNs jump_ns = 0;   // its first packet's time after the stream's expected time
    int packets = 0;
    std::uint64_t missing = 0;  // slots of gaps between its packets
    std::array<std::uint64_t, kReasons> dropped{};
  };

  TimeVerdict accept_in_sequence(core::TimeNs t, core::TimeNs end, std::uint64_t missing);
  TimeVerdict outlier(TimeVerdict reason, driver::DataType type, core::TimeNs t, core::TimeNs end,
                      core::TimeNs nominal);
  void remember(core::TimeNs t);
  std::uint64_t& reason_counter(TimeVerdict reason);

  PacketTimelineConfig c_;
  PacketTimelineCounters counters_;
  bool has_stream_ = false;
  driver::DataType type_ = driver::DataType::extended_cartesian;
  core::TimeNs nominal_ = 0;   // the stream's full-packet span
  core::TimeNs expected_ = 0;  // end of the newest in-sequence packet's records
  std::uint64_t refused_since_accept_ = 0;
  std::array<core::TimeNs, kRing> recent_{};  // start times of the last accepted packets
  std::size_t recent_count_ = 0;
  std::size_t recent_next_ = 0;
  std::array<core::TimeNs, kRing> missing_{};  // slots of recent gaps not filled yet
  std::size_t missing_count_ = 0;
  Candidate candidate_;
};

}  // namespace uavtrack::pipeline
