#include "datagram_decoder.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "uavtrack/driver/data_packet.hpp"

namespace uavtrack::pipeline {

bool DatagramDecoder::decode(std::span<const std::uint8_t> payload, PointBlock& block) {
  const auto header = driver::decode_packet_header(payload);
  if (header && header->data_type == driver::DataType::imu) {
    if (driver::decode_imu_packet(payload)) {
      ++counters_.imu_packets;
      return false;
    }
  }
  const auto packet = driver::decode_point_packet(payload, block.points);
  if (!packet) {
    ++counters_.rejected;
    const auto reason = static_cast<std::size_t>(packet.error());
    if (reason < kDecodeErrorCount) ++counters_.rejected_by_reason[reason];
    return false;
  }
  block.count = static_cast<std::uint32_t>(packet->point_count);
  ++counters_.packets;
  counters_.points += packet->point_count;
  counters_.last_status_code = packet->header.status_code;
  counters_.last_timestamp_type = static_cast<std::uint8_t>(packet->header.timestamp_type);

  const auto& layout = driver::layout_of(packet->header.data_type);
  const std::int64_t interval =
      layout.record_interval_ns * static_cast<std::int64_t>(layout.records_per_packet);
  const std::int64_t t = packet->time_ns;
  if (have_last_ && interval == last_interval_ns_ && interval > 0) {
    // In double: a device's clock may jump anywhere in int64 (reboot, new time source).
    const double late = static_cast<double>(t) - static_cast<double>(expected_next_ns_);
    if (late > 0.8 * static_cast<double>(interval)) {  // over 1.8 packet intervals apart
      ++counters_.gaps;
      const double lost = std::min(1e12, std::round(late / static_cast<double>(interval)));
      counters_.lost_packets_estimate += static_cast<std::uint64_t>(lost);
    }
  }
  have_last_ = true;
  last_interval_ns_ = interval;
  // Saturating: the next packet is expected one packet later, unless that is past int64.
  const std::int64_t span =
      static_cast<std::int64_t>(packet->record_count) * layout.record_interval_ns;
  expected_next_ns_ = t > INT64_MAX - span ? INT64_MAX : t + span;
  return true;
}

}  // namespace uavtrack::pipeline
