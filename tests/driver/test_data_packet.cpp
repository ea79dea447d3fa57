#include "uavtrack/driver/data_packet.hpp"

#include <array>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "test_bytes.hpp"

using namespace uavtrack::driver;
using test::hex;
using uavtrack::core::Point;

// Counts heap allocations, so that the decoder can be shown to make none. Not under the
// sanitizers: their runtime supplies operator new to shared libraries, which a replacement here
// cannot pair with. GCC cannot see that the replaced operator new is malloc and warns about the
// matching free.
#if defined(__SANITIZE_ADDRESS__)
#define UAVTRACK_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UAVTRACK_TEST_SANITIZED 1
#endif
#endif

namespace {
std::atomic<std::size_t> g_allocations{0};
#ifdef UAVTRACK_TEST_SANITIZED
constexpr bool kCountingAllocations = false;
#else
constexpr bool kCountingAllocations = true;
#endif
}  // namespace

#ifndef UAVTRACK_TEST_SANITIZED
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t /*n*/) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

namespace {

using PointArray = std::array<Point, kMaxPointsPerPacket>;

// Header bytes: version 5, slot 1, id 1, reserved, status, timestamp type, data type, time.
std::vector<std::uint8_t> header_bytes(std::uint8_t data_type, std::uint64_t time_ns,
                                       std::uint8_t ts_type = 0, std::uint32_t status = 0) {
  std::vector<std::uint8_t> b{5, 1, 1, 0};
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(status >> (8 * i)));
  b.push_back(ts_type);
  b.push_back(data_type);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(time_ns >> (8 * i)));
  return b;
}

void append(std::vector<std::uint8_t>& b, const std::vector<std::uint8_t>& more) {
  b.insert(b.end(), more.begin(), more.end());
}

Point pt(float x, float y, float z, std::uint8_t refl = 0, std::uint8_t tag = 0) {
  Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.reflectivity = refl;
  p.tag = tag;
  return p;
}

PacketHeader header_for(DataType type, std::int64_t t = 5'000'000) {
  auto h = make_packet_header(type, TimestampType::none, t);
  REQUIRE(h);
  return *h;
}

}  // namespace

TEST_CASE("header fields decode from the 18 header bytes", "[driver][data_packet]") {
  auto b = header_bytes(2, 0x0102030405060708ULL, 4, 0x80008200U);
  b[1] = 3;  // slot
  b[2] = 2;  // lidar id
  const auto h = decode_packet_header(b);
  REQUIRE(h);
  CHECK(h->version == 5);
  CHECK(h->slot == 3);
  CHECK(h->lidar_id == 2);
  CHECK(h->status_code == 0x80008200U);
  CHECK(h->timestamp_type == TimestampType::pps);
  CHECK(h->data_type == DataType::extended_cartesian);
  CHECK(h->timestamp == std::array<std::uint8_t, 8>{8, 7, 6, 5, 4, 3, 2, 1});
}

TEST_CASE("type 2 packet decodes by hand-made bytes", "[driver][data_packet]") {
  auto b = header_bytes(2, 1'000'000, 0, 0x00000200U);
  append(b, hex("E8030000 30F8FFFF B80B0000 32 10"));  // (1000, -2000, 3000) mm, refl 50, tag 0x10
  append(b, hex("00000000 00000000 00000000 00 00"));  // no return
  append(b, hex("01000000 FFFFFFFF 00000000 FF 2A"));
  PointArray out{};
  const auto r = decode_point_packet(b, out);
  REQUIRE(r);
  CHECK(r->record_count == 3);
  CHECK(r->point_count == 3);
  CHECK(r->time_ns == 1'000'000);
  CHECK(r->header.status_code == 0x00000200U);

  CHECK(out[0].x == Approx(1.0F));
  CHECK(out[0].y == Approx(-2.0F));
  CHECK(out[0].z == Approx(3.0F));
  CHECK(out[0].reflectivity == 50);
  CHECK(out[0].tag == 0x10);
  CHECK(out[0].t_ns == 1'000'000);

  CHECK(out[1].x == 0.0F);  // no-return slot kept as (0, 0, 0)
  CHECK(out[1].y == 0.0F);
  CHECK(out[1].z == 0.0F);
  CHECK(out[1].t_ns == 1'004'167);

  CHECK(out[2].x == Approx(0.001F));
  CHECK(out[2].y == Approx(-0.001F));
  CHECK(out[2].reflectivity == 255);
  CHECK(out[2].tag == 0x2A);
  CHECK(out[2].t_ns == 1'008'334);
}

TEST_CASE("type 0 has no tag and 10 us between points", "[driver][data_packet]") {
  auto b = header_bytes(0, 500);
  append(b, hex("10270000 00000000 00000000 07"));  // 10 m
  append(b, hex("00000000 10270000 00000000 08"));
  PointArray out{};
  const auto r = decode_point_packet(b, out);
  REQUIRE(r);
  CHECK(r->point_count == 2);
  CHECK(out[0].x == Approx(10.0F));
  CHECK(out[0].reflectivity == 7);
  CHECK(out[0].tag == 0);
  CHECK(out[1].y == Approx(10.0F));
  CHECK(out[1].t_ns == 10'500);
}

TEST_CASE("spherical types 1 and 3 put depth first", "[driver][data_packet]") {
  auto b = header_bytes(3, 0);
  append(b, hex("10270000 2823 0000 05 01"));  // 10 m, theta 90.00, phi 0    -> +x
  append(b, hex("10270000 2823 2823 06 02"));  // 10 m, theta 90.00, phi 90   -> +y
  append(b, hex("10270000 0000 0000 07 03"));  // 10 m, theta 0               -> +z
  append(b, hex("00000000 2823 2823 00 00"));  // no return: depth 0 -> (0, 0, 0)
  append(b, hex("E8030000 9411 5046 08 04"));  // 1 m, theta 45, phi 180     -> (-0.707, 0, 0.707)
  PointArray out{};
  const auto r = decode_point_packet(b, out);
  REQUIRE(r);
  REQUIRE(r->point_count == 5);
  const float m = 1e-5F;
  CHECK(out[0].x == Approx(10.0F));
  CHECK(out[0].y == Approx(0.0F).margin(m));
  CHECK(out[0].z == Approx(0.0F).margin(m * 100));
  CHECK(out[1].x == Approx(0.0F).margin(m * 100));
  CHECK(out[1].y == Approx(10.0F));
  CHECK(out[2].z == Approx(10.0F));
  CHECK(out[2].x == Approx(0.0F).margin(m));
  CHECK(out[3].x == 0.0F);
  CHECK(out[3].y == 0.0F);
  CHECK(out[3].z == 0.0F);
  CHECK(out[4].x == Approx(-std::sqrt(0.5F)));
  CHECK(out[4].y == Approx(0.0F).margin(m));
  CHECK(out[4].z == Approx(std::sqrt(0.5F)));
  CHECK(out[4].reflectivity == 8);
  CHECK(out[4].tag == 4);
  CHECK(out[4].t_ns == 4 * 4'167);

  auto b1 = header_bytes(1, 0);
  append(b1, hex("10270000 2823 0000 05"));  // type 1: no tag
  const auto r1 = decode_point_packet(b1, out);
  REQUIRE(r1);
  CHECK(out[0].x == Approx(10.0F));
  CHECK(out[0].reflectivity == 5);
  CHECK(out[0].tag == 0);
}

TEST_CASE("dual records: both returns share the record's time", "[driver][data_packet]") {
  auto b = header_bytes(4, 100);
  append(b, hex("E8030000 00000000 00000000 0A 10  D0070000 00000000 00000000 0B 20"));
  append(b, hex("00000000 00000000 00000000 00 00  B80B0000 00000000 00000000 0C 20"));
  PointArray out{};
  const auto r = decode_point_packet(b, out);
  REQUIRE(r);
  CHECK(r->record_count == 2);
  REQUIRE(r->point_count == 4);
  CHECK(out[0].x == Approx(1.0F));
  CHECK(out[0].tag == 0x10);
  CHECK(out[1].x == Approx(2.0F));
  CHECK(out[1].tag == 0x20);
  CHECK(out[0].t_ns == 100);
  CHECK(out[1].t_ns == 100);
  CHECK(out[2].x == 0.0F);
  CHECK(out[3].x == Approx(3.0F));
  CHECK(out[2].t_ns == 4'267);
  CHECK(out[3].t_ns == 4'267);
}

TEST_CASE("dual and triple spherical records put the angles first", "[driver][data_packet]") {
  auto b = header_bytes(5, 0);
  // theta 90, phi 90; depth 1 m refl 1 tag 0x10; depth 2 m refl 2 tag 0x20
  append(b, hex("2823 2823 E8030000 01 10 D0070000 02 20"));
  PointArray out{};
  auto r = decode_point_packet(b, out);
  REQUIRE(r);
  REQUIRE(r->point_count == 2);
  CHECK(out[0].y == Approx(1.0F));
  CHECK(out[1].y == Approx(2.0F));
  CHECK(out[0].reflectivity == 1);
  CHECK(out[1].tag == 0x20);

  auto b8 = header_bytes(8, 0);
  // theta 0 (straight up the z axis); depths 1, 2, 3 m.
  append(b8, hex("0000 0000 E8030000 01 10 D0070000 02 20 B80B0000 03 30"));
  append(b8, hex("0000 0000 00000000 00 00 00000000 00 00 00000000 00 00"));
  r = decode_point_packet(b8, out);
  REQUIRE(r);
  REQUIRE(r->point_count == 6);
  CHECK(out[0].z == Approx(1.0F));
  CHECK(out[1].z == Approx(2.0F));
  CHECK(out[2].z == Approx(3.0F));
  CHECK(out[2].tag == 0x30);
  CHECK(out[2].t_ns == 0);
  CHECK(out[3].t_ns == 4'167);
  CHECK(out[5].z == 0.0F);
}

TEST_CASE("every point type round-trips a full packet", "[driver][data_packet]") {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> mm(-200'000, 200'000);
  std::uniform_int_distribution<int> byte(0, 255);
  for (const PacketLayout& l : kPacketLayouts) {
    if (l.format == PointFormat::imu) continue;
    CAPTURE(static_cast<int>(l.type));
    std::vector<Point> in(l.max_points());
    for (std::size_t i = 0; i < in.size(); ++i) {
      in[i] = pt(static_cast<float>(mm(rng)) * 1e-3F, static_cast<float>(mm(rng)) * 1e-3F,
                 static_cast<float>(mm(rng)) * 1e-3F, static_cast<std::uint8_t>(byte(rng)),
                 static_cast<std::uint8_t>(byte(rng)));
      if (i % 7 == 3) in[i] = pt(0, 0, 0);  // some no-return slots
      // Returns of one spherical record share a direction.
      if (l.format == PointFormat::spherical && i % l.returns_per_record != 0) {
        const Point& first = in[i - i % l.returns_per_record];
        const float s = 0.5F + static_cast<float>(i % l.returns_per_record);
        in[i].x = first.x * s;
        in[i].y = first.y * s;
        in[i].z = first.z * s;
      }
    }
    const PacketHeader h = header_for(l.type, 77'000'000);
    std::vector<std::uint8_t> bytes(l.full_packet_size());
    const auto n = encode_point_packet(bytes, h, in);
    REQUIRE(n);
    CHECK(*n == l.full_packet_size());

    PointArray out{};
    const auto r = decode_point_packet(bytes, out);
    REQUIRE(r);
    CHECK(r->header == h);
    CHECK(r->record_count == l.records_per_packet);
    REQUIRE(r->point_count == in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      CAPTURE(i);
      const double range = std::sqrt(static_cast<double>(in[i].x) * in[i].x +
                                     static_cast<double>(in[i].y) * in[i].y +
                                     static_cast<double>(in[i].z) * in[i].z);
      // Cartesian: whole millimetres come back exactly (to float precision). Spherical: depth
      // to the mm, angles to 0.01 degree.
      const double tol =
          l.format == PointFormat::cartesian ? 1e-6 * (1 + range) : 1e-3 + range * 2.0e-4;
      CHECK(std::abs(out[i].x - in[i].x) <= tol);
      CHECK(std::abs(out[i].y - in[i].y) <= tol);
      CHECK(std::abs(out[i].z - in[i].z) <= tol);
      CHECK(out[i].reflectivity == in[i].reflectivity);
      CHECK(out[i].tag == (l.has_tag ? in[i].tag : 0));
      CHECK(out[i].t_ns == 77'000'000 + static_cast<std::int64_t>(i / l.returns_per_record) *
                                            l.record_interval_ns);
    }
  }
}

TEST_CASE("Cartesian millimetres survive encode, decode and re-encode exactly",
          "[driver][data_packet]") {
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> mm(-260'000, 260'000);
  const PacketHeader h = header_for(DataType::extended_cartesian);
  std::vector<std::uint8_t> first(1362);
  std::vector<Point> in(96);
  for (auto& p : in) {
    p = pt(static_cast<float>(mm(rng)) / 1000.0F, static_cast<float>(mm(rng)) / 1000.0F,
           static_cast<float>(mm(rng)) / 1000.0F, 1, 2);
  }
  REQUIRE(encode_point_packet(first, h, in));
  PointArray out{};
  REQUIRE(decode_point_packet(first, out));
  std::vector<std::uint8_t> second(1362);
  REQUIRE(encode_point_packet(second, h, std::span<const Point>(out.data(), 96)));
  CHECK(first == second);
}

TEST_CASE("IMU packet round-trips and decodes by hand-made bytes", "[driver][data_packet]") {
  auto b = header_bytes(6, 42);
  append(
      b,
      hex("0000803F 000000BF 00000000 00000000 00000000 0000803F"));  // gyro x 1, y -0.5; acc z 1
  REQUIRE(b.size() == 42);
  const auto r = decode_imu_packet(b);
  REQUIRE(r);
  CHECK(r->time_ns == 42);
  CHECK(r->sample.gyro_rad_s == std::array<float, 3>{1.0F, -0.5F, 0.0F});
  CHECK(r->sample.acc_g == std::array<float, 3>{0.0F, 0.0F, 1.0F});

  const ImuSample s{{0.01F, -0.02F, 0.03F}, {0.1F, -0.2F, 0.98F}};
  std::array<std::uint8_t, 42> out{};
  const PacketHeader h = header_for(DataType::imu, 123);
  REQUIRE(encode_imu_packet(out, h, s).value() == 42);
  const auto back = decode_imu_packet(out);
  REQUIRE(back);
  CHECK(back->sample == s);
  CHECK(back->header == h);
  CHECK(back->time_ns == 123);
}

TEST_CASE("packets carry every timestamp type", "[driver][data_packet]") {
  const std::int64_t utc =
      1631710800LL * 1'000'000'000LL + 250'000'000LL;  // 2021-09-15 13:00:00.25
  struct Case {
    TimestampType type;
    std::int64_t ns;
  };
  for (const Case c :
       {Case{TimestampType::none, 12'345}, Case{TimestampType::ptp, 1'700'000'000'000'000'000LL},
        Case{TimestampType::gps_utc, utc}, Case{TimestampType::pps, 999'000'000}}) {
    CAPTURE(static_cast<int>(c.type));
    const auto h = make_packet_header(DataType::extended_cartesian, c.type, c.ns);
    REQUIRE(h);
    std::array<std::uint8_t, 1362> bytes{};
    const std::vector<Point> in(96, pt(1, 2, 3));
    REQUIRE(encode_point_packet(bytes, *h, in));
    PointArray out{};
    const auto r = decode_point_packet(bytes, out);
    REQUIRE(r);
    CHECK(r->time_ns == c.ns);
    CHECK(out[95].t_ns == c.ns + 95 * 4'167);
  }
}

TEST_CASE("bad point packets are rejected with the right reason", "[driver][data_packet]") {
  PointArray out{};
  const auto full = [] {
    std::vector<std::uint8_t> b(1362);
    const std::vector<Point> in(96, pt(1, 2, 3));
    REQUIRE(encode_point_packet(b, header_for(DataType::extended_cartesian), in));
    return b;
  }();
  auto first = [&](std::size_t n) { return std::span<const std::uint8_t>(full).first(n); };

  for (std::size_t n = 0; n < 18; ++n) {
    CHECK(decode_point_packet(first(n), out).error() == DecodeError::truncated);
    CHECK(decode_packet_header(first(n)).error() == DecodeError::truncated);
  }
  CHECK(decode_point_packet(first(18), out).error() == DecodeError::truncated);  // no records
  CHECK(decode_point_packet(first(18 + 13), out).error() == DecodeError::length_mismatch);
  CHECK(decode_point_packet(first(1361), out).error() == DecodeError::length_mismatch);
  CHECK(decode_point_packet(first(18 + 14), out)->point_count == 1);  // a short, whole packet

  auto longer = full;
  longer.resize(1362 + 14);  // 97 records
  CHECK(decode_point_packet(longer, out).error() == DecodeError::length_mismatch);

  auto version = full;
  version[0] = 4;
  CHECK(decode_point_packet(version, out).error() == DecodeError::bad_version);

  auto type = full;
  type[9] = 9;
  CHECK(decode_point_packet(type, out).error() == DecodeError::unknown_type);
  type[9] = 6;
  CHECK(decode_point_packet(type, out).error() == DecodeError::wrong_data_type);

  auto stamp = full;
  stamp[8] = 2;
  CHECK(decode_point_packet(stamp, out).error() == DecodeError::unknown_timestamp_type);
  stamp[8] = 5;
  CHECK(decode_point_packet(stamp, out).error() == DecodeError::unknown_timestamp_type);
  stamp[8] = 3;  // the bytes of a raw ns count are not a UTC date
  CHECK(decode_point_packet(stamp, out).error() == DecodeError::bad_timestamp);

  std::array<Point, 95> small{};
  CHECK(decode_point_packet(full, small).error() == DecodeError::output_too_small);
}

TEST_CASE("bad IMU packets are rejected with the right reason", "[driver][data_packet]") {
  std::array<std::uint8_t, 43> b{};
  REQUIRE(encode_imu_packet(b, header_for(DataType::imu), ImuSample{}));
  const std::span<const std::uint8_t> all(b);
  CHECK(decode_imu_packet(all.first(42)).has_value());
  CHECK(decode_imu_packet(all.first(41)).error() == DecodeError::truncated);
  CHECK(decode_imu_packet(all).error() == DecodeError::length_mismatch);
  PointArray out{};
  CHECK(decode_point_packet(all.first(42), out).error() == DecodeError::wrong_data_type);

  std::array<std::uint8_t, 1362> points{};
  const std::vector<Point> in(96);
  REQUIRE(encode_point_packet(points, header_for(DataType::extended_cartesian), in));
  CHECK(decode_imu_packet(points).error() == DecodeError::wrong_data_type);
}

TEST_CASE("encoding refuses what the wire cannot carry", "[driver][data_packet]") {
  std::array<std::uint8_t, 1400> out{};
  const PacketHeader cart = header_for(DataType::extended_cartesian);
  const PacketHeader dual = header_for(DataType::dual_extended_cartesian);
  const std::vector<Point> ok(96, pt(1, 1, 1));

  CHECK(encode_point_packet(out, cart, {}).error() == EncodeError::bad_point_count);
  CHECK(encode_point_packet(out, cart, std::vector<Point>(97)).error() ==
        EncodeError::bad_point_count);
  CHECK(encode_point_packet(out, dual, std::vector<Point>(3)).error() ==
        EncodeError::bad_point_count);
  CHECK(encode_point_packet(std::span<std::uint8_t>(out).first(1361), cart, ok).error() ==
        EncodeError::buffer_too_small);
  CHECK(encode_point_packet(out, header_for(DataType::imu), ok).error() ==
        EncodeError::wrong_data_type);
  PacketHeader unknown = cart;
  unknown.data_type = static_cast<DataType>(9);
  CHECK(encode_point_packet(out, unknown, ok).error() == EncodeError::wrong_data_type);
  CHECK(encode_imu_packet(out, cart, ImuSample{}).error() == EncodeError::wrong_data_type);
  CHECK(encode_imu_packet(std::span<std::uint8_t>(out).first(41), header_for(DataType::imu),
                          ImuSample{})
            .error() == EncodeError::buffer_too_small);

  auto far = ok;
  far[5].x = 3.0e6F;  // 3000 km does not fit int32 mm
  CHECK(encode_point_packet(out, cart, far).error() == EncodeError::value_out_of_range);
  auto nan = ok;
  nan[0].y = std::nanf("");
  CHECK(encode_point_packet(out, cart, nan).error() == EncodeError::value_out_of_range);
  CHECK(encode_point_packet(out, header_for(DataType::extended_spherical), nan).error() ==
        EncodeError::value_out_of_range);
  CHECK(make_packet_header(DataType::extended_cartesian, TimestampType::none, -1).error() ==
        EncodeError::bad_time);
}

TEST_CASE("decoding allocates nothing", "[driver][data_packet]") {
  std::vector<std::vector<std::uint8_t>> packets;
  for (const PacketLayout& l : kPacketLayouts) {
    std::vector<std::uint8_t> b(l.full_packet_size());
    if (l.format == PointFormat::imu) {
      REQUIRE(encode_imu_packet(b, header_for(l.type), ImuSample{}));
    } else {
      REQUIRE(encode_point_packet(b, header_for(l.type),
                                  std::vector<Point>(l.max_points(), pt(1, 2, 3))));
    }
    packets.push_back(std::move(b));
  }
  PointArray out{};
  const std::size_t before = g_allocations.load();
  std::size_t decoded = 0;
  for (const auto& b : packets) {
    if (b.size() == 42) {
      decoded += decode_imu_packet(b).has_value() ? 1 : 0;
    } else {
      decoded += decode_point_packet(b, out).has_value() ? 1 : 0;
    }
  }
  const std::size_t after = g_allocations.load();
  CHECK(decoded == kPacketLayouts.size());
  if (kCountingAllocations) {
    CHECK(after == before);
  } else {
    WARN("allocation counting is off in sanitizer builds");
  }
}

TEST_CASE("random garbage is rejected or decoded within bounds, never read past",
          "[driver][data_packet]") {
  std::mt19937 rng(424242);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> size(0, 1500);
  PointArray out{};
  int accepted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<std::uint8_t> buf(size(rng));  // exact size: ASan sees any overread
    for (auto& b : buf) b = static_cast<std::uint8_t>(byte(rng));
    if (trial % 2 == 0 && buf.size() >= 18) {  // plausible headers reach the record decoders
      buf[0] = 5;
      buf[8] = static_cast<std::uint8_t>(trial % 5 == 0 ? 3 : 0);
      buf[9] = static_cast<std::uint8_t>(trial % 9);
      buf[17] = 0;  // keep raw times representable
      const auto& l = kPacketLayouts[buf[9]];
      const std::size_t records = 1 + buf.size() % l.records_per_packet;
      buf.resize(std::min<std::size_t>(18 + records * l.record_size, 1500));
    }
    const auto r = decode_point_packet(buf, out);
    if (r) {
      ++accepted;
      CHECK(r->point_count <= out.size());
      CHECK(r->point_count > 0);
    }
    const auto imu = decode_imu_packet(buf);
    if (imu) CHECK(buf.size() == 42);
  }
  CHECK(accepted > 1000);
}
