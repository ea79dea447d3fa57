// Golden tests of the .lvx 1.1 reader on the file of lvx_golden.hpp, made byte by byte.
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "lvx_golden.hpp"
#include "uavtrack/driver/data_packet.hpp"
#include "uavtrack/recording/byte_stream.hpp"
#include "uavtrack/recording/lvx_reader.hpp"

using namespace uavtrack;
using namespace uavtrack::recording;

using namespace lvx_golden;

TEST_CASE("the golden .lvx: headers, device extrinsics, frames and SDK packets") {
  const auto file = golden_file();
  REQUIRE(file.size() == 88 + 24 + 2 * 1363 + 24 + 43 + 1363);
  MemoryByteStream in(file);
  LvxReader r(in, "golden.lvx");
  REQUIRE(r.open());
  const LvxHeader& h = r.header();
  CHECK(h.frame_duration_ms == 50);
  REQUIRE(h.devices.size() == 1);
  const LvxDevice& d = h.devices[0];
  CHECK(d.lidar_code == "0TFDG3B006H2Z11");
  CHECK(d.hub_code.empty());
  CHECK(std::string(device_type_name(d.type)) == "Horizon");
  CHECK(d.extrinsic_enabled);
  CHECK(d.roll_deg == 1.5F);
  CHECK(d.pitch_deg == -2.0F);
  CHECK(d.yaw_deg == 90.0F);
  CHECK(d.z_m == 1.25F);

  LvxPackage p;
  REQUIRE(r.next(p) == LvxReader::Next::package);
  CHECK(p.frame_index == 0);
  CHECK(p.offset == 88 + 24);
  CHECK(p.packet.size() == kType2Package - 1);  // exactly an SDK data packet
  std::array<core::Point, driver::kMaxPointsPerPacket> pts{};
  const auto packet = driver::decode_point_packet(p.packet, pts);
  REQUIRE(packet);
  CHECK(packet->time_ns == 1'000'000);
  CHECK(pts[0].x == Approx(1.0));
  CHECK(pts[0].y == Approx(-0.5));
  CHECK(pts[0].z == Approx(0.25));
  CHECK(pts[0].reflectivity == 100);
  CHECK(pts[0].tag == 0x10);
  REQUIRE(r.next(p) == LvxReader::Next::package);
  REQUIRE(r.next(p) == LvxReader::Next::package);
  CHECK(p.frame_index == 1);
  CHECK(driver::decode_imu_packet(p.packet));
  REQUIRE(r.next(p) == LvxReader::Next::package);
  CHECK(r.next(p) == LvxReader::Next::end);
  CHECK(r.counters().frames == 2);
  CHECK(r.counters().by_data_type[2] == 3);
  CHECK(r.counters().by_data_type[6] == 1);
  CHECK(r.error().empty());
}

TEST_CASE("a .lvx cut inside a frame gives its whole packages, then the place of the damage") {
  auto file = golden_file();
  file.resize(88 + 24 + 1363 + 700);  // inside frame 0's second package
  MemoryByteStream in(file);
  LvxReader r(in, "cut.lvx");
  REQUIRE(r.open());
  LvxPackage p;
  CHECK(r.next(p) == LvxReader::Next::package);
  CHECK(r.next(p) == LvxReader::Next::error);
  CHECK_THAT(r.error(), Catch::Contains("cut.lvx: byte 1475") &&
                            Catch::Contains("frame 0 is cut short") &&
                            Catch::Contains("2063 of its 2726 bytes"));
}

TEST_CASE("a wrong signature, version, magic, data type or frame offset is named") {
  const auto golden = golden_file();
  const auto error_of = [](std::vector<std::uint8_t> bytes, bool open_only) {
    MemoryByteStream in(std::move(bytes));
    LvxReader r(in, "x.lvx");
    if (!r.open()) return r.error();
    LvxPackage p;
    while (r.next(p) == LvxReader::Next::package) {
    }
    return open_only ? std::string("opened") : r.error();
  };
  auto b = golden;
  b[0] = 'L';
  CHECK_THAT(error_of(b, true), Catch::Contains("byte 0") && Catch::Contains("livox_tech"));
  b = golden;
  b[17] = 0;  // version 1.0.0.0
  CHECK_THAT(error_of(b, true), Catch::Contains("version 1.0.0.0"));
  b = golden;
  b[20] = 0;
  CHECK_THAT(error_of(b, true), Catch::Contains("byte 20") && Catch::Contains("0xAC0EA767"));
  b = golden;
  b[88 + 24 + 10] = 9;  // the first package's data type
  CHECK_THAT(error_of(b, false), Catch::Contains("byte 112") && Catch::Contains("data type 9"));
  b = golden;
  b[88] = 89;  // frame 0 says it starts at byte 89
  CHECK_THAT(error_of(b, false),
             Catch::Contains("byte 88") && Catch::Contains("starts at byte 89"));
  b = golden;
  b.resize(88 + 10);
  CHECK_THAT(error_of(b, false), Catch::Contains("inside the header of frame 0"));
}
