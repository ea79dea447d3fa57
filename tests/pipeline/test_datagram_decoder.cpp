#include <catch2/catch.hpp>
#include <vector>

#include "datagram_decoder.hpp"
#include "uavtrack/driver/data_packet.hpp"

using namespace uavtrack;

namespace {
// A full Horizon packet (type 2, 96 points) whose first point is at t_ns.
std::vector<std::uint8_t> packet(std::int64_t t_ns) {
  std::vector<core::Point> pts(96, core::Point{1.0F, 2.0F, 3.0F, 10, 0, 0});
  const auto h = driver::make_packet_header(driver::DataType::extended_cartesian,
                                            driver::TimestampType::none, t_ns, 0x200);
  REQUIRE(h);
  std::vector<std::uint8_t> out(driver::kMaxDataPacketSize);
  const auto n = driver::encode_point_packet(out, *h, pts);
  REQUIRE(n);
  out.resize(*n);
  return out;
}
constexpr std::int64_t kPacketNs = 96 * 4167;

// Feeds the packets that confirm a stream ending just before t_ns.
void start_stream(pipeline::DatagramDecoder& d, std::int64_t t_ns) {
  pipeline::PointBlock b;
  for (int k = 4; k > 0; --k) d.decode(packet(t_ns - k * kPacketNs), b);
  REQUIRE(d.counters().packets == 1);
}
}  // namespace

TEST_CASE("point packets decode into a block with per-point times") {
  pipeline::DatagramDecoder d;
  start_stream(d, 5'000'000);
  pipeline::PointBlock b;
  REQUIRE(d.decode(packet(5'000'000), b));
  CHECK(b.count == 96);
  CHECK(b.points[0].t_ns == 5'000'000);
  CHECK(b.points[95].t_ns == 5'000'000 + 95 * 4167);
  CHECK(b.points[7].x == Approx(1.0));
  CHECK(d.counters().packets == 2);
  CHECK(d.counters().points == 2 * 96);
  CHECK(d.counters().time.unconfirmed == 3);
  CHECK(d.counters().last_status_code == 0x200);
}

TEST_CASE("rejected datagrams are counted by reason, IMU packets are counted apart") {
  pipeline::DatagramDecoder d;
  pipeline::PointBlock b;
  auto bad_version = packet(0);
  bad_version[0] = 4;
  CHECK_FALSE(d.decode(bad_version, b));
  const std::vector<std::uint8_t> tiny = {5, 1};
  CHECK_FALSE(d.decode(tiny, b));
  auto odd_length = packet(0);
  odd_length.pop_back();
  CHECK_FALSE(d.decode(odd_length, b));
  std::vector<std::uint8_t> imu(42, 0);
  const auto h = driver::make_packet_header(driver::DataType::imu, driver::TimestampType::none, 0);
  REQUIRE(driver::encode_imu_packet(imu, *h, driver::ImuSample{}));
  CHECK_FALSE(d.decode(imu, b));
  const auto& c = d.counters();
  CHECK(c.rejected == 3);
  CHECK(c.imu_packets == 1);
  CHECK(c.rejected_by_reason[static_cast<std::size_t>(driver::DecodeError::bad_version)] == 1);
  CHECK(c.rejected_by_reason[static_cast<std::size_t>(driver::DecodeError::truncated)] == 1);
  CHECK(c.rejected_by_reason[static_cast<std::size_t>(driver::DecodeError::length_mismatch)] == 1);
}

TEST_CASE("a jump in sensor time is a gap, with the number of packets it lost") {
  pipeline::DatagramDecoder d;
  pipeline::PointBlock b;
  std::int64_t t = 1'000'000'000;
  start_stream(d, t);
  for (int i = 0; i < 10; ++i, t += kPacketNs) REQUIRE(d.decode(packet(t), b));
  CHECK(d.counters().gaps == 0);
  t += 3 * kPacketNs;  // three packets missing
  REQUIRE(d.decode(packet(t), b));
  CHECK(d.counters().gaps == 1);
  CHECK(d.counters().lost_packets_estimate == 3);
}

TEST_CASE("a packet whose time fits nowhere in the stream is dropped, not a gap") {
  pipeline::DatagramDecoder d;
  pipeline::PointBlock b;
  std::int64_t t = 1'000'000'000;
  start_stream(d, t);
  CHECK_FALSE(d.decode(packet(9'000'000'000'000'000'000LL), b));
  REQUIRE(d.decode(packet(t), b));
  CHECK_FALSE(d.decode(packet(t), b));  // a duplicate
  const auto& c = d.counters();
  CHECK(c.time.future == 1);
  CHECK(c.time.duplicate == 1);
  CHECK(c.gaps == 0);
  CHECK(c.lost_packets_estimate == 0);
  CHECK(c.packets == 2);
}

TEST_CASE("an undecodable datagram from the device stands in the slot it took") {
  pipeline::DatagramDecoder d;
  pipeline::PointBlock b;
  std::int64_t t = 1'000'000'000;
  start_stream(d, t);
  auto damaged = packet(t);
  damaged[0] = 4;  // version byte corrupted
  CHECK_FALSE(d.decode(damaged, b));
  REQUIRE(d.decode(packet(t + kPacketNs), b));
  CHECK(d.counters().gaps == 1);
  CHECK(d.counters().lost_packets_estimate == 0);
  REQUIRE(d.decode(packet(t + 3 * kPacketNs), b));
  CHECK(d.counters().lost_packets_estimate == 1);
}
