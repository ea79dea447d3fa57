#include "datagram_decoder.hpp"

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
  const std::int64_t interval = layout.record_interval_ns * static_cast<std::int64_t>(layout.records_per_packet);
  const std::int64_t t = packet->time_ns;
  if (have_last_ && interval == last_interval_ns_ && interval > 0) {
    const std::int64_t late = t - expected_next_ns_;
    if (late * 10 > interval * 8) {  // more than 1.8 packet intervals from the previous one
      ++counters_.gaps;
      counters_.lost_packets_estimate += static_cast<std::uint64_t>((late + interval / 2) / interval);
    }
  }
  have_last_ = true;
  last_interval_ns_ = interval;
  expected_next_ns_ = t + static_cast<std::int64_t>(packet->record_count) * layout.record_interval_ns;
  return true;
}

}  // namespace uavtrack::pipeline
