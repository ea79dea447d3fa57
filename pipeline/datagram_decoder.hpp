#pragma once
// Data datagrams to point blocks, with counts of what was rejected and why. Every decoded point
// packet's time is checked against its stream (PacketTimeline) before its points go on: the
// protocol has no checksum and no sequence number, so a gap in the sensor's timestamps is lost
// packets and a time that fits nowhere is a packet to drop.

#include <array>
#include <cstdint>
#include <span>

#include "packet_timeline.hpp"
#include "point_block.hpp"
#include "uavtrack/driver/result.hpp"

namespace uavtrack::pipeline {

inline constexpr std::size_t kDecodeErrorCount =
    static_cast<std::size_t>(driver::DecodeError::output_too_small) + 1;

struct DecoderCounters {
  std::uint64_t packets = 0;      // point packets passed on (their times fit the stream)
  std::uint64_t points = 0;       // ... and their points
  std::uint64_t imu_packets = 0;  // decoded and not used by the tracker
  std::uint64_t rejected = 0;     // not decodable, all reasons
  std::array<std::uint64_t, kDecodeErrorCount> rejected_by_reason{};  // by driver::DecodeError
  PacketTimelineCounters time;              // the verdicts on the decoded point packets' times
  std::uint64_t gaps = 0;                   // time.gaps
  std::uint64_t lost_packets_estimate = 0;  // time.lost
  std::uint32_t last_status_code = 0;
  std::uint8_t last_timestamp_type = 0;
};

class DatagramDecoder {
 public:
  explicit DatagramDecoder(const PacketTimelineConfig& timeline = {}) : timeline_(timeline) {}
  // Fills block from payload; false when the datagram is not a point packet or its time does not
  // fit the stream (counted either way).
  bool decode(std::span<const std::uint8_t> payload, PointBlock& block);
  const DecoderCounters& counters() const { return counters_; }

 private:
  DecoderCounters counters_;
  PacketTimeline timeline_;
};

}  // namespace uavtrack::pipeline
