// `uavtrack info`: one report for every kind of recording.
#include <catch2/catch.hpp>
#include <fstream>

#include "bag_fixture.hpp"
#include "lvx_golden.hpp"
#include "synthetic_capture.hpp"
#include "uavtrack/recording/recording_info.hpp"

using namespace uavtrack;
using namespace uavtrack::recording;

TEST_CASE("info on a capture: streams, data types, timestamp type, length") {
  TempDir dir("info-pcap");
  capture::SyntheticCaptureSpec spec;
  spec.trajectory = synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0);
  spec.seconds = 0.5;
  REQUIRE(capture::write_synthetic_capture(spec, dir.file("c.pcap"), dir.file("c.gt.tum")).ok);
  const RecordingInfo i = describe_recording(dir.file("c.pcap"));
  CHECK(i.error.empty());
  CHECK_THAT(i.text, Catch::Contains("kind      pcap") && Catch::Contains("records   1250") &&
                         Catch::Contains("127.0.0.2:60001 -> port 56001: 1250 datagrams") &&
                         Catch::Contains("type 2 x 1250") &&
                         Catch::Contains("0 (no sync: ns since power-on)") &&
                         Catch::Contains("duration  0.500 s"));
}

TEST_CASE("info on a bag: topics, types, counts, the point layout and its times") {
  const RecordingInfo i = describe_recording(bag_fixture::bag("custom_none.bag"));
  CHECK(i.error.empty());
  CHECK_THAT(
      i.text,
      Catch::Contains("ROS 1 bag (format 2.0), indexed") &&
          Catch::Contains("/livox/lidar  livox_ros_driver/CustomMsg  12 messages, 10.0 Hz") &&
          Catch::Contains("first message 240 points, times: timebase + offset_time") &&
          Catch::Contains("/vrpn_client_node/uav/pose  geometry_msgs/PoseStamped  120") &&
          Catch::Contains("md5sum e4d6829bdfe657cb6c21a746c86b21a6"));
  const RecordingInfo crash = describe_recording(bag_fixture::bag("crash_lz4.bag"));
  CHECK_THAT(crash.text, Catch::Contains("no index"));
  CHECK_THAT(crash.error, Catch::Contains("never closed"));
}

TEST_CASE("info on an .lvx: version, devices with their extrinsics, frames and packets") {
  TempDir dir("info-lvx");
  const auto bytes = lvx_golden::golden_file();
  std::ofstream(dir.file("g.lvx"), std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  const RecordingInfo i = describe_recording(dir.file("g.lvx"));
  CHECK(i.error.empty());
  CHECK_THAT(i.text,
             Catch::Contains("format version 1.1.0.0, 50 ms frames") &&
                 Catch::Contains("device 0: Horizon (type 3), broadcast code '0TFDG3B006H2Z11'") &&
                 Catch::Contains("extrinsics enabled: roll 1.500, pitch -2.000, yaw 90.000 deg, "
                                 "x 0.100, y -0.200, z 1.250 m") &&
                 Catch::Contains("frames    2") && Catch::Contains("type 2 x 3 type 6 x 1"));
  std::ofstream(dir.file("x.bin")) << "hello";
  CHECK_THAT(describe_recording(dir.file("x.bin")).error, Catch::Contains("not a recording"));
  CHECK(describe_recording(dir.file("none")).cannot_open);
}
