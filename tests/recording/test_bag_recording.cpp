// Bags written by Debian's python3-rosbag (tests/recording/write_test_bags.py) read through the
// recorded-data source.
#include <catch2/catch.hpp>
#include <filesystem>
#include <vector>

#include "bag_fixture.hpp"
#include "uavtrack/recording/bag_poses.hpp"
#include "uavtrack/recording/bag_recording.hpp"
#include "uavtrack/recording/recorded_source.hpp"

using namespace uavtrack;
using namespace uavtrack::recording;
using namespace bag_fixture;

namespace {

struct ReadBack {
  std::vector<std::vector<core::Point>> messages;
  std::string error;
  std::string summary;
  std::optional<std::int64_t> receive_minus_sensor;
};

ReadBack read_all(const std::string& path, const std::string& topic = {}) {
  ReadBack out;
  OpenedRecording o = open_recording(path, RecordingOptions{{}, topic});
  if (!o.source) {
    out.error = o.error;
    return out;
  }
  REQUIRE(o.source->kind() == RecordingKind::ros1_bag);
  RecordedItem item;
  while (o.source->next(item)) {
    REQUIRE(item.kind == RecordedItem::Kind::points);
    out.messages.emplace_back(item.points.begin(), item.points.end());
  }
  out.error = o.source->error();
  out.summary = o.source->describe();
  out.receive_minus_sensor = dynamic_cast<const BagRecording&>(*o.source).receive_minus_sensor_ns();
  return out;
}

void check_points(const ReadBack& r, int messages, bool per_point_time) {
  REQUIRE(static_cast<int>(r.messages.size()) == messages);
  for (int i = 0; i < messages; ++i) {
    const auto& m = r.messages[static_cast<std::size_t>(i)];
    REQUIRE(static_cast<int>(m.size()) == kPoints);
    for (int j = 0; j < kPoints; ++j) {
      const core::Point& p = m[static_cast<std::size_t>(j)];
      INFO("message " << i << " point " << j);
      REQUIRE(p.x == x_of(i, j));
      REQUIRE(p.y == y_of(i, j));
      REQUIRE(p.z == z_of(i, j));
      REQUIRE(p.reflectivity == j % 256);
      const std::int64_t base = kT0 + i * kPeriod;
      if (per_point_time)
        REQUIRE(p.t_ns == base + 1000 * j);
      else  // spread over the message's period in their order
        REQUIRE(p.t_ns == base + kPeriod * j / kPoints);
    }
  }
}

}  // namespace

TEST_CASE("uncompressed, bz2 and lz4 chunks give every point with timebase + offset_time") {
  for (const char* name : {"custom_none.bag", "custom_bz2.bag", "custom_lz4.bag"}) {
    INFO(name);
    const ReadBack r = read_all(bag(name));
    CHECK(r.error.empty());
    check_points(r, kMessages, true);
    for (const auto& m : r.messages)
      for (std::size_t j = 0; j < m.size(); ++j) REQUIRE(m[j].tag == j % 7);
    CHECK_THAT(r.summary, Catch::Contains("12 messages on /livox/lidar") &&
                              Catch::Contains("per point: timebase + offset_time"));
    // Received 2 ms after the last point on a clock 1.5 s ahead.
    CHECK(r.receive_minus_sensor == 1'502'000'000);
  }
  CHECK_THAT(read_all(bag("custom_lz4.bag")).summary, Catch::Contains("lz4"));
  CHECK_THAT(read_all(bag("custom_bz2.bag")).summary, Catch::Contains("bz2"));
}

TEST_CASE("a CustomPoint without offset_time is spread over the period, timestep is skipped") {
  const ReadBack old = read_all(bag("custom_old.bag"));
  CHECK(old.error.empty());
  check_points(old, kMessages, false);
  CHECK_THAT(old.summary,
             Catch::Contains("no per-point time") && Catch::Contains("spread over its period"));
  for (const auto& m : old.messages)
    for (const auto& p : m) REQUIRE(p.tag == 0);  // that version has no tag

  const ReadBack step = read_all(bag("custom_timestep.bag"));
  CHECK(step.error.empty());
  check_points(step, kMessages, true);
  CHECK_THAT(step.summary, Catch::Contains("timestep after timebase"));
}

TEST_CASE("a PointCloud2 is read by its declared fields, time from its timestamp field") {
  const ReadBack r = read_all(bag("cloud.bag"));
  CHECK(r.error.empty());
  REQUIRE(r.messages.size() == kMessages);
  for (int i = 0; i < kMessages; ++i)
    for (int j = 0; j < kPoints; ++j) {
      const core::Point& p = r.messages[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      REQUIRE(p.x == x_of(i, j));
      REQUIRE(p.z == z_of(i, j));
      REQUIRE(p.reflectivity == j % 256);
      REQUIRE(p.tag == j % 7);
      // float64 ns near 1.7e18 hold steps of 256 ns.
      REQUIRE(std::abs(p.t_ns - (kT0 + i * kPeriod + 1000 * j)) <= 256);
    }
  CHECK_THAT(r.summary, Catch::Contains("field 'timestamp' (float64, absolute ns)"));
}

TEST_CASE("several LiDAR topics need --topic, no LiDAR topic is a bad recording") {
  OpenedRecording o = open_recording(bag("two_lidars.bag"), {});
  CHECK_FALSE(o.source);
  CHECK_FALSE(o.bad_recording);  // the user chooses
  CHECK_THAT(o.error, Catch::Contains("/avia/livox/lidar (3 messages)") &&
                          Catch::Contains("/ouster/points (3 messages)") &&
                          Catch::Contains("--topic"));
  const ReadBack avia = read_all(bag("two_lidars.bag"), "/avia/livox/lidar");
  CHECK(avia.error.empty());
  check_points(avia, 3, true);
  const ReadBack ouster = read_all(bag("two_lidars.bag"), "/ouster/points");
  CHECK(ouster.messages.size() == 3);

  o = open_recording(bag("two_lidars.bag"), RecordingOptions{{}, "/nothing"});
  CHECK_THAT(o.error, Catch::Contains("no topic /nothing") && Catch::Contains("/ouster/points"));

  o = open_recording(bag("mocap_only.bag"), {});
  CHECK_FALSE(o.source);
  CHECK(o.bad_recording);
  CHECK_THAT(o.error, Catch::Contains("mocap_only.bag") && Catch::Contains("no LiDAR topic"));
  o = open_recording(bag("mocap_only.bag"), RecordingOptions{{}, "/vrpn_client_node/uav/pose"});
  CHECK(o.bad_recording);
  CHECK_THAT(o.error, Catch::Contains("geometry_msgs/PoseStamped, not LiDAR points"));
}

TEST_CASE("a bag cut short is read up to the damage, which is named with file and byte") {
  TempDir dir("bag-cut");
  const std::string cut = dir.file("cut.bag");
  std::filesystem::copy_file(bag("custom_lz4.bag"), cut);
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) * 2 / 3);
  const ReadBack r = read_all(cut);
  CHECK(r.messages.size() >= 4);
  CHECK(r.messages.size() < kMessages);
  check_points(r, static_cast<int>(r.messages.size()), true);
  CHECK_THAT(r.error, Catch::Contains("cut.bag: byte ") && Catch::Contains("cut short"));

  // Cut inside the bag header: nothing to read, one clear error.
  std::filesystem::resize_file(cut, 100);
  OpenedRecording o = open_recording(cut, {});
  CHECK(o.bad_recording);
  CHECK_THAT(o.error, Catch::Contains("cut.bag: byte 13") && Catch::Contains("bag header"));
}

TEST_CASE("a recorder that died: no index, the last chunk left open") {
  // Uncompressed: the open chunk's records are all there.
  const ReadBack none = read_all(bag("crash_none.bag"));
  CHECK(none.error.empty());
  check_points(none, kMessages, true);
  CHECK_THAT(none.summary, Catch::Contains("no index") && Catch::Contains("left open"));
  // lz4: what the closed chunks hold, then the open chunk named as the place it stopped.
  const ReadBack lz4 = read_all(bag("crash_lz4.bag"));
  CHECK(lz4.messages.size() >= 4);
  check_points(lz4, static_cast<int>(lz4.messages.size()), true);
  CHECK_THAT(lz4.error, Catch::Contains("crash_lz4.bag: byte ") && Catch::Contains("never closed"));
}

TEST_CASE("ground truth poses from a bag topic, with the bag's receive-time offset") {
  const BagPoses p = read_bag_poses(bag("custom_none.bag"), "/vrpn_client_node/uav/pose");
  CHECK(p.error.empty());
  CHECK(p.type == "geometry_msgs/PoseStamped");
  REQUIRE(p.poses.size() == 120);
  for (std::size_t n = 0; n < p.poses.size(); ++n) {
    const auto i = static_cast<std::int64_t>(n / 10), k = static_cast<std::int64_t>(n % 10);
    REQUIRE(p.poses[n].stamp_ns == kT0 + i * kPeriod + k * 10'000'000 - 250'000'000);
    REQUIRE(p.poses[n].position.x() == Approx(1.0 + 0.1 * static_cast<double>(n)));
  }
  // Received 1 ms after the LiDAR-clock time on the bag clock (1.5 s ahead; the truth 0.25 s
  // behind the LiDAR).
  CHECK(p.receive_minus_stamp_ns == 1'751'000'000);
  const BagPoses none = read_bag_poses(bag("custom_none.bag"), "/mocap");
  CHECK_THAT(none.error, Catch::Contains("no message on truth topic /mocap"));
}
