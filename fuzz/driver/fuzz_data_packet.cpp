// libFuzzer target: data-packet decoding (points and IMU).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/data_packet.hpp"

using namespace uavtrack::driver;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  std::array<uavtrack::core::Point, kMaxPointsPerPacket> out{};

  // Also decode into a span that may be too short, taking its length from the input.
  const std::size_t capacity = size > 0 ? data[size - 1] % (kMaxPointsPerPacket + 1) : 0;
  const auto points = decode_point_packet(bytes, std::span(out).first(capacity));
  if (points) {
    if (points->point_count == 0 || points->point_count > capacity) std::abort();
    const PacketLayout& l = layout_of(points->header.data_type);
    if (size != protocol::kDataHeaderSize + points->record_count * l.record_size) std::abort();
    const auto& last = out[points->point_count - 1];
    const auto expected_t = points->time_ns + static_cast<std::int64_t>(points->record_count - 1) *
                                                  l.record_interval_ns;
    if (last.t_ns != expected_t) std::abort();
    if (l.format == PointFormat::cartesian && !std::isfinite(last.x)) std::abort();
  }
  const auto full = decode_point_packet(bytes, out);
  if (points && !full) std::abort();

  const auto imu = decode_imu_packet(bytes);
  if (imu && size != layout_of(DataType::imu).full_packet_size()) std::abort();
  return 0;
}
