#include "uavtrack/driver/packet_layout.hpp"

#include <catch2/catch.hpp>
#include <cstdint>

using namespace uavtrack::driver;

TEST_CASE("layout table matches the protocol's data-type table", "[driver][packet_layout]") {
  struct Row {
    DataType type;
    std::size_t point_size;
    std::size_t per_packet;
    std::size_t returns;
    std::size_t payload;
    std::int64_t interval_ns;
  };
  const Row rows[] = {
      {DataType::cartesian, 13, 100, 1, 1318, 10'000},
      {DataType::spherical, 9, 100, 1, 918, 10'000},
      {DataType::extended_cartesian, 14, 96, 1, 1362, 4'167},
      {DataType::extended_spherical, 10, 96, 1, 978, 4'167},
      {DataType::dual_extended_cartesian, 28, 48, 2, 1362, 4'167},
      {DataType::dual_extended_spherical, 16, 48, 2, 786, 4'167},
      {DataType::imu, 24, 1, 0, 42, 0},
      {DataType::triple_extended_cartesian, 42, 30, 3, 1278, 4'167},
      {DataType::triple_extended_spherical, 22, 30, 3, 678, 4'167},
  };
  for (const Row& r : rows) {
    const PacketLayout* l = find_layout(static_cast<std::uint8_t>(r.type));
    REQUIRE(l != nullptr);
    CAPTURE(static_cast<int>(r.type));
    CHECK(l->type == r.type);
    CHECK(l->record_size == r.point_size);
    CHECK(l->records_per_packet == r.per_packet);
    CHECK(l->returns_per_record == r.returns);
    CHECK(l->full_packet_size() == r.payload);
    CHECK(l->record_interval_ns == r.interval_ns);
    CHECK(&layout_of(r.type) == l);
  }
}

TEST_CASE("every return fits inside its record", "[driver][packet_layout]") {
  for (const PacketLayout& l : kPacketLayouts) {
    if (l.format == PointFormat::imu) continue;
    CAPTURE(static_cast<int>(l.type));
    const std::size_t last = l.first_return_offset + (l.returns_per_record - 1) * l.return_stride;
    const std::size_t value_bytes = l.format == PointFormat::cartesian ? 12 : 4;
    CHECK(last + value_bytes <= l.record_size);
    CHECK(last + l.reflectivity_offset < l.record_size);
    if (l.has_tag) CHECK(last + l.tag_offset < l.record_size);
    if (l.format == PointFormat::spherical) CHECK(l.theta_offset + 4 <= l.record_size);
    // Every six-line packet starts on laser line 0.
    if (l.record_interval_ns == 4'167) CHECK(l.records_per_packet % 6 == 0);
  }
}

TEST_CASE("unknown data types have no layout", "[driver][packet_layout]") {
  CHECK(find_layout(9) == nullptr);
  CHECK(find_layout(255) == nullptr);
  CHECK(kMaxPointsPerPacket == 100);
  CHECK(kMaxDataPacketSize == 1362);
}
