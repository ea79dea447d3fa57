#pragma once
// The layout of every data-packet type, as data. Parsing and encoding code reads its offsets,
// sizes and timing from this table and nowhere else.
//
// A record is what one firing produces: one, two or three returns sharing one time.
//   Cartesian returns: x i32 +0, y i32 +4, z i32 +8 (mm), reflectivity +12, tag +13.
//   Spherical returns: depth u32 +0 (mm), reflectivity and tag at per-type offsets; theta and
//   phi (u16, 0.01 degree) are shared by the record at theta_offset and theta_offset + 2.

#include <array>
#include <cstddef>
#include <cstdint>

#include "uavtrack/driver/protocol_constants.hpp"

namespace uavtrack::driver {

// Data-packet byte 9.
enum class DataType : std::uint8_t {
  cartesian = 0,
  spherical = 1,
  extended_cartesian = 2,
  extended_spherical = 3,
  dual_extended_cartesian = 4,
  dual_extended_spherical = 5,
  imu = 6,
  triple_extended_cartesian = 7,
  triple_extended_spherical = 8,
};
inline constexpr std::size_t kDataTypeCount = 9;

enum class PointFormat : std::uint8_t { cartesian, spherical, imu };

struct PacketLayout {
  DataType type;
  PointFormat format;
  std::size_t record_size;         // bytes per record
  std::size_t records_per_packet;  // nominal record count of a full packet
  std::size_t returns_per_record;  // 1, 2 or 3 (0 for IMU)
  bool has_tag;
  std::int64_t record_interval_ns;  // time from one record to the next
  std::size_t first_return_offset;  // offset of return 0 within the record
  std::size_t return_stride;        // distance between returns within the record
  std::size_t reflectivity_offset;  // within a return
  std::size_t tag_offset;           // within a return (when has_tag)
  std::size_t theta_offset;         // within the record (spherical only)

  [[nodiscard]] constexpr std::size_t full_packet_size() const {
    return protocol::kDataHeaderSize + record_size * records_per_packet;
  }
  [[nodiscard]] constexpr std::size_t max_points() const {
    return records_per_packet * returns_per_record;
  }
};

inline constexpr std::array<PacketLayout, kDataTypeCount> kPacketLayouts{{
    // type, format, record size, records, returns, tag, interval, return0, stride, refl, tag, theta
    {DataType::cartesian, PointFormat::cartesian, 13, 100, 1, false,
     protocol::kOneLinePointIntervalNs, 0, 13, 12, 0, 0},
    {DataType::spherical, PointFormat::spherical, 9, 100, 1, false,
     protocol::kOneLinePointIntervalNs, 0, 9, 8, 0, 4},
    {DataType::extended_cartesian, PointFormat::cartesian, 14, 96, 1, true,
     protocol::kSixLinePointIntervalNs, 0, 14, 12, 13, 0},
    {DataType::extended_spherical, PointFormat::spherical, 10, 96, 1, true,
     protocol::kSixLinePointIntervalNs, 0, 10, 8, 9, 4},
    {DataType::dual_extended_cartesian, PointFormat::cartesian, 28, 48, 2, true,
     unconfirmed::kDualRecordIntervalNs, 0, 14, 12, 13, 0},
    {DataType::dual_extended_spherical, PointFormat::spherical, 16, 48, 2, true,
     unconfirmed::kDualRecordIntervalNs, 4, 6, 4, 5, 0},
    {DataType::imu, PointFormat::imu, 24, 1, 0, false, 0, 0, 0, 0, 0, 0},
    {DataType::triple_extended_cartesian, PointFormat::cartesian, 42, 30, 3, true,
     unconfirmed::kTripleRecordIntervalNs, 0, 14, 12, 13, 0},
    {DataType::triple_extended_spherical, PointFormat::spherical, 22, 30, 3, true,
     unconfirmed::kTripleRecordIntervalNs, 4, 6, 4, 5, 0},
}};

// The payload sizes the protocol states for full packets.
static_assert(kPacketLayouts[0].full_packet_size() == 1318);
static_assert(kPacketLayouts[1].full_packet_size() == 918);
static_assert(kPacketLayouts[2].full_packet_size() == 1362);
static_assert(kPacketLayouts[3].full_packet_size() == 978);
static_assert(kPacketLayouts[4].full_packet_size() == 1362);
static_assert(kPacketLayouts[5].full_packet_size() == 786);
static_assert(kPacketLayouts[6].full_packet_size() == 42);
static_assert(kPacketLayouts[7].full_packet_size() == 1278);
static_assert(kPacketLayouts[8].full_packet_size() == 678);

// Most points any packet type yields; an output span this long fits every packet.
inline constexpr std::size_t kMaxPointsPerPacket = 100;
// Largest full packet of any type.
inline constexpr std::size_t kMaxDataPacketSize = 1362;

// The layout of a data-type byte, or nullptr if the byte names no known type.
constexpr const PacketLayout* find_layout(std::uint8_t data_type) {
  return data_type < kDataTypeCount ? &kPacketLayouts[data_type] : nullptr;
}
constexpr const PacketLayout& layout_of(DataType type) {
  return kPacketLayouts[static_cast<std::size_t>(type)];
}

}  // namespace uavtrack::driver

namespace uavtrack::driver::detail {
constexpr bool layout_maxima_hold() {
  std::size_t points = 0;
  std::size_t bytes = 0;
  for (const PacketLayout& l : kPacketLayouts) {
    points = l.max_points() > points ? l.max_points() : points;
    bytes = l.full_packet_size() > bytes ? l.full_packet_size() : bytes;
  }
  return points == kMaxPointsPerPacket && bytes == kMaxDataPacketSize;
}
static_assert(layout_maxima_hold());
}  // namespace uavtrack::driver::detail
