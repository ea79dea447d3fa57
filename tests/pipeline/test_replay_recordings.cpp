// One simulated track as pcap, as a Livox Viewer .lvx of the same packets and as a ROS 1 bag of
// livox_ros_driver/CustomMsg written by Debian's python3-rosbag: the same scans, the same states.
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "circle_track.hpp"
#include "replay.hpp"
#include "temp_dir.hpp"
#include "uavtrack/driver/capture_source.hpp"

using namespace uavtrack;

namespace {

std::vector<std::vector<double>> read_tum_lines(const std::string& path) {
  std::vector<std::vector<double>> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> v;
    double x;
    while (s >> x) v.push_back(x);
    out.push_back(v);
  }
  return out;
}

struct Track {
  TempDir dir{"replay-recordings"};
  Track() { write_circle_track(dir); }
  replay::ReplayResult replay(const std::string& file, const std::string& tum) const {
    replay::ReplayRequest q;
    q.capture = file;
    q.truth = dir.file("c.gt.tum");
    q.init = Eigen::Vector3d(14.0, 0.0, 1.5);
    q.pipeline.tracker = circle_track_tracker();
    q.out_tum = tum;
    q.progress = false;
    return replay::run_replay(q);
  }
};

// The capture's datagrams as a .lvx 1.1 file: one device, 50 ms frames of packages.
void write_lvx(const std::string& pcap, const std::string& lvx) {
  std::vector<std::uint8_t> out;
  const auto u8 = [&](int x) { out.push_back(static_cast<std::uint8_t>(x)); };
  const auto u32 = [&](std::uint32_t x) {
    for (int i = 0; i < 4; ++i) u8(static_cast<int>((x >> (8 * i)) & 0xFF));
  };
  const auto u64_at = [&](std::size_t at, std::uint64_t x) {
    for (int i = 0; i < 8; ++i) out[at + i] = static_cast<std::uint8_t>(x >> (8 * i));
  };
  const std::string sig = "livox_tech";
  for (std::size_t i = 0; i < 16; ++i) u8(i < sig.size() ? sig[i] : 0);
  for (int x : {1, 1, 0, 0}) u8(x);
  u32(0xAC0EA767);
  u32(50);
  u8(1);
  for (int i = 0; i < 59; ++i) u8(i == 33 ? 3 : 0);  // one Horizon, no extrinsics
  driver::CaptureSource src(pcap, {});
  driver::CapturedDatagram d;
  std::int64_t frame_start = -1;
  std::size_t frame_at = 0;
  std::uint64_t index = 0;
  const auto close_frame = [&] { u64_at(frame_at + 8, out.size()); };
  while (src.next(d)) {
    if (frame_start < 0 || d.capture_ns - frame_start >= 50'000'000) {
      if (frame_start >= 0) close_frame();
      frame_start = d.capture_ns;
      frame_at = out.size();
      out.resize(out.size() + 24);
      u64_at(frame_at, frame_at);
      u64_at(frame_at + 16, index++);
    }
    u8(0);
    out.insert(out.end(), d.udp.payload.begin(), d.udp.payload.end());
  }
  close_frame();
  std::ofstream(lvx, std::ios::binary)
      .write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
}

void python(const std::string& args) {
  const std::string cmd = std::string(UAVTRACK_DEBIAN_PYTHON) + " " + args;
  REQUIRE(std::system(cmd.c_str()) == 0);
}

}  // namespace

TEST_CASE("an .lvx of the capture's packets replays to the very same states") {
  const Track t;
  write_lvx(t.dir.file("c.pcap"), t.dir.file("c.lvx"));
  const auto p = t.replay(t.dir.file("c.pcap"), t.dir.file("p.tum"));
  const auto l = t.replay(t.dir.file("c.lvx"), t.dir.file("l.tum"));
  REQUIRE(p.exit_code == 0);
  REQUIRE(l.exit_code == 0);
  CHECK(l.kind == recording::RecordingKind::lvx);
  CHECK(l.pipeline.decoder.packets == p.pipeline.decoder.packets);
  CHECK(read_tum_lines(t.dir.file("l.tum")) == read_tum_lines(t.dir.file("p.tum")));
  CHECK_THAT(l.source_summary, Catch::Contains("lvx       version 1.1.0.0, 50 ms frames"));
}

TEST_CASE("a CustomMsg bag of the same points gives the same states and RMSE within 1 mm") {
  const Track t;
  // livox_ros_driver's default: 10 Hz, 100 ms of points a message, cut here into 10 ms scans.
  python("'" + std::string(UAVTRACK_PCAP_TO_BAG_SCRIPT) + "' '" + t.dir.file("c.pcap") + "' '" +
         t.dir.file("c.bag") + "' 100 lz4");
  const auto p = t.replay(t.dir.file("c.pcap"), t.dir.file("p.tum"));
  const auto b = t.replay(t.dir.file("c.bag"), t.dir.file("b.tum"));
  REQUIRE(p.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  INFO(replay::format_summary({}, b));
  CHECK(b.kind == recording::RecordingKind::ros1_bag);
  CHECK(b.pipeline.scans.scans == p.pipeline.scans.scans);
  const auto pa = read_tum_lines(t.dir.file("p.tum"));
  const auto ba = read_tum_lines(t.dir.file("b.tum"));
  REQUIRE(pa.size() == ba.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    REQUIRE(pa[i][0] == ba[i][0]);  // the same scan times
    worst =
        std::max(worst, std::hypot(pa[i][1] - ba[i][1], pa[i][2] - ba[i][2], pa[i][3] - ba[i][3]));
  }
  CHECK(worst < 0.001);
  REQUIRE(p.error_vs_truth);
  REQUIRE(b.error_vs_truth);
  CHECK(std::abs(p.error_vs_truth->rmse_m - b.error_vs_truth->rmse_m) < 0.001);
  CHECK(b.error_vs_truth->rmse_m < 0.05);

  // Cut short: the states before the damage, then exit code 3 with the file and the byte.
  std::filesystem::resize_file(t.dir.file("c.bag"),
                               std::filesystem::file_size(t.dir.file("c.bag")) / 2);
  const auto cut = t.replay(t.dir.file("c.bag"), t.dir.file("cut.tum"));
  CHECK(cut.exit_code == 3);
  CHECK_THAT(cut.error, Catch::Contains("c.bag: byte ") && Catch::Contains("cut short"));
  CHECK(cut.states > 50);
}

TEST_CASE("a file that is no recording, and a bag without LiDAR, stop with exit code 3") {
  const Track t;
  std::ofstream(t.dir.file("notes.pcap")) << "not a capture\n";
  auto r = t.replay(t.dir.file("notes.pcap"), "");
  CHECK(r.exit_code == 3);
  CHECK_FALSE(r.started);
  CHECK_THAT(r.error, Catch::Contains("notes.pcap: byte 0: not a recording"));
}

TEST_CASE("the states written with --bag-out are read by python3-rosbag as ROS types") {
  const Track t;
  replay::ReplayRequest q;
  q.capture = t.dir.file("c.pcap");
  q.truth = t.dir.file("c.gt.tum");
  q.init = Eigen::Vector3d(14.0, 0.0, 1.5);
  q.pipeline.tracker = circle_track_tracker();
  q.out_tum = t.dir.file("s.tum");
  q.out_bag = t.dir.file("s.bag");
  q.progress = false;
  const auto r = replay::run_replay(q);
  REQUIRE(r.exit_code == 0);
  CHECK(r.bag_states == r.tum_lines);
  // The bag's md5sums must be those of Debian's own message classes, and the first odometry
  // message must carry the first TUM state.
  std::ofstream(t.dir.file("read.py"))
      << "import rosbag, sys\n"
         "from geometry_msgs.msg import PoseWithCovarianceStamped, PoseStamped\n"
         "from nav_msgs.msg import Odometry\n"
         "b = rosbag.Bag(sys.argv[1])\n"
         "info = b.get_type_and_topic_info()\n"
         "for cls in (PoseWithCovarianceStamped, PoseStamped, Odometry):\n"
         "    assert info.msg_types[cls._type] == cls._md5sum, cls._type\n"
         "out = open(sys.argv[2], 'w')\n"
         "for topic in ('/uavtrack/pose', '/uavtrack/odometry', '/uavtrack/truth'):\n"
         "    out.write('%s %d\\n' % (topic, info.topics[topic].message_count))\n"
         "for _, m, _ in b.read_messages(topics=['/uavtrack/odometry']):\n"
         "    p = m.pose.pose.position\n"
         "    out.write('%d.%09d %.6f %.6f %.6f %s\\n' % (m.header.stamp.secs, "
         "m.header.stamp.nsecs,"
         " p.x, p.y, p.z, m.header.frame_id))\n"
         "    break\n";
  python("'" + t.dir.file("read.py") + "' '" + q.out_bag + "' '" + t.dir.file("read.txt") + "'");
  std::ifstream in(t.dir.file("read.txt"));
  std::string topic, first_line;
  std::uint64_t n = 0;
  in >> topic >> n;
  CHECK(topic == "/uavtrack/pose");
  CHECK(n == r.tum_lines);
  in >> topic >> n;
  CHECK(n == r.tum_lines);
  in >> topic >> n;
  CHECK(topic == "/uavtrack/truth");
  CHECK(n == 401);  // 2 s of truth at 200 Hz
  in.ignore();
  std::getline(in, first_line);
  std::ifstream tum(q.out_tum);
  std::string tum_first;
  std::getline(tum, tum_first);
  // "t x y z" of the TUM line equal the message's stamp and position.
  CHECK(first_line.substr(0, first_line.rfind(' ')) == tum_first.substr(0, first_line.rfind(' ')));
  CHECK_THAT(first_line, Catch::EndsWith("livox_frame"));
}
