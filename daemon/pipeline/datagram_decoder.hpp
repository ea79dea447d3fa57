#pragma once
// Data datagrams to point blocks, with counts of what was rejected and why, and of the gaps in the
// sensor's timestamps (the protocol has no sequence number: a gap is lost packets).

#include <array>
#include <cstdint>
#include <span>

#include "point_block.hpp"
#include "uavtrack/driver/result.hpp"

namespace uavtrack::pipeline {

inline constexpr std::size_t kDecodeErrorCount =
    static_cast<std::size_t>(driver::DecodeError::output_too_small) + 1;

struct DecoderCounters {
  std::uint64_t packets = 0;  // point packets decoded
  std::uint64_t points = 0;
  std::uint64_t imu_packets = 0;  // decoded and not used by the tracker
  std::uint64_t rejected = 0;     // all reasons
  std::array<std::uint64_t, kDecodeErrorCount> rejected_by_reason{};  // by driver::DecodeError
  std::uint64_t gaps = 0;  // timestamp jumps over 1.8 packet intervals
  std::uint64_t lost_packets_estimate = 0;
  std::uint32_t last_status_code = 0;
  std::uint8_t last_timestamp_type = 0;
};

class DatagramDecoder {
 public:
  // Fills block from payload; false when the datagram is not a point packet (counted).
  bool decode(std::span<const std::uint8_t> payload, PointBlock& block);
  const DecoderCounters& counters() const { return counters_; }

 private:
  DecoderCounters counters_;
  bool have_last_ = false;
  std::int64_t expected_next_ns_ = 0;
  std::int64_t last_interval_ns_ = 0;
};

}  // namespace uavtrack::pipeline
