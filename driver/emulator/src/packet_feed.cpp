#include "uavtrack/driver/emulator/packet_feed.hpp"

#include <array>
#include <mutex>

namespace uavtrack::driver::emulator {

std::size_t PointPacketFeed::next_packet(const PacketRequest& request,
                                         std::span<std::uint8_t> out) {
  const PacketLayout& layout = layout_of(request.data_type);
  if (layout.format == PointFormat::imu) return 0;
  PointRequest points;
  points.time_ns = request.time_ns;
  points.record_interval_ns = layout.record_interval_ns;
  points.records = layout.records_per_packet;
  points.returns_per_record = layout.returns_per_record;
  std::array<core::Point, kMaxPointsPerPacket> buffer{};
  const std::span<core::Point> slots(buffer.data(), layout.max_points());
  points_->fill(points, slots);
  const auto header = make_packet_header(request.data_type, request.timestamp_type, request.time_ns,
                                         request.status_word);
  if (!header) return 0;
  const auto size = encode_point_packet(out, *header, slots);
  return size ? *size : 0;
}

void QueuedPointFeed::push(std::span<const core::Point> points) {
  const std::lock_guard lock(mutex_);
  queue_.insert(queue_.end(), points.begin(), points.end());
}

void QueuedPointFeed::fill(const PointRequest& /*request*/, std::span<core::Point> out) {
  const std::lock_guard lock(mutex_);
  for (auto& p : out) {
    if (queue_.empty()) break;
    p = queue_.front();
    queue_.pop_front();
  }
}

std::size_t QueuedPointFeed::waiting() const {
  const std::lock_guard lock(mutex_);
  return queue_.size();
}

}  // namespace uavtrack::driver::emulator
