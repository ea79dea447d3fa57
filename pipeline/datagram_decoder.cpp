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
    timeline_.note_refused();
    return false;
  }
  const TimeVerdict verdict =
      timeline_.judge(packet->header.data_type, packet->time_ns, packet->record_count);
  counters_.time = timeline_.counters();
  counters_.gaps = counters_.time.gaps;
  counters_.lost_packets_estimate = counters_.time.lost;
  if (!is_accepted(verdict)) return false;

  block.count = static_cast<std::uint32_t>(packet->point_count);
  ++counters_.packets;
  counters_.points += packet->point_count;
  counters_.last_status_code = packet->header.status_code;
  counters_.last_timestamp_type = static_cast<std::uint8_t>(packet->header.timestamp_type);
  return true;
}

}  // namespace uavtrack::pipeline
