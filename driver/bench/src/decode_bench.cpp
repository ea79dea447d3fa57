#include "uavtrack/driver/bench/decode_bench.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/data_packet.hpp"

namespace uavtrack::driver::bench {

namespace {

constexpr std::size_t kDistinctPackets = 16;
constexpr std::size_t kPointsPerPacket = layout_of(DataType::extended_cartesian).max_points();

using PacketBytes =
    std::array<std::uint8_t, layout_of(DataType::extended_cartesian).full_packet_size()>;

// A plausible Horizon packet: points spread over the field of view at 5-60 m.
PacketBytes make_packet(std::size_t index) {
  std::array<core::Point, kPointsPerPacket> points{};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double k = static_cast<double>(index * points.size() + i);
    const double range = 5.0 + std::fmod(k * 0.37, 55.0);
    const double azimuth = std::fmod(k * 0.013, 1.4) - 0.7;
    const double elevation = std::fmod(k * 0.007, 0.44) - 0.22;
    points[i].x = static_cast<float>(range * std::cos(elevation) * std::cos(azimuth));
    points[i].y = static_cast<float>(range * std::cos(elevation) * std::sin(azimuth));
    points[i].z = static_cast<float>(range * std::sin(elevation));
    points[i].reflectivity = static_cast<std::uint8_t>(k);
    points[i].tag = static_cast<std::uint8_t>(0x10U);
  }
  const auto header = make_packet_header(DataType::extended_cartesian, TimestampType::none,
                                         static_cast<std::int64_t>(index) * 400'000);
  PacketBytes bytes{};
  if (!header || !encode_point_packet(bytes, *header, points)) {
    throw std::logic_error("decode bench: could not encode its input packet");
  }
  return bytes;
}

}  // namespace

DecodeBenchResult bench_decode(std::size_t packets) {
  std::array<PacketBytes, kDistinctPackets> inputs{};
  for (std::size_t i = 0; i < inputs.size(); ++i) inputs[i] = make_packet(i);
  std::array<core::Point, kMaxPointsPerPacket> out{};

  DecodeBenchResult result;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < packets; ++i) {
    const auto decoded = decode_point_packet(inputs[i % kDistinctPackets], out);
    if (!decoded) throw std::logic_error("decode bench: a packet failed to decode");
    result.points += decoded->point_count;
    const core::Point& last = out[decoded->point_count - 1];
    result.checksum += static_cast<std::size_t>(last.t_ns) + last.reflectivity +
                       static_cast<std::size_t>(std::lround(last.x * 1000.0F));
  }
  const auto stop = std::chrono::steady_clock::now();

  result.packets = packets;
  result.seconds = std::chrono::duration<double>(stop - start).count();
  if (result.seconds > 0.0) {
    result.packets_per_second = static_cast<double>(packets) / result.seconds;
    result.ns_per_packet = result.seconds * 1e9 / static_cast<double>(packets);
  }
  return result;
}

double bench_decode_packets_per_second(std::size_t packets) {
  return bench_decode(packets).packets_per_second;
}

}  // namespace uavtrack::driver::bench
