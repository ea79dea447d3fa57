#include "uavtrack/horizon/track_writer.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "uavtrack/driver/data_packet.hpp"
#include "uavtrack/driver/pcap_writer.hpp"
#include "uavtrack/driver/protocol_constants.hpp"

namespace uavtrack::horizon {

namespace {

constexpr std::uint32_t kDeviceIp = 0x7F000002;  // 127.0.0.2
constexpr std::uint32_t kHostIp = 0x7F000001;    // 127.0.0.1
constexpr std::uint16_t kDevicePort = 60001;
constexpr std::uint16_t kDataPort = driver::protocol::kHostDataPort;
constexpr std::int64_t kSendDelayNs = 20'000;  // a datagram leaves 20 us after its last record

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string json_text(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::string json_intervals(const std::vector<Interval>& v) {
  std::string out = "[";
  char buf[64];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s[%.3f, %.3f]", i ? ", " : "", v[i].from_s, v[i].to_s);
    out += buf;
  }
  return out + "]";
}

void write_tum_line(std::FILE* f, core::TimeNs ns, const TrajectoryState& s) {
  std::fprintf(f, "%lld.%09lld %.6f %.6f %.6f 0 0 %.9f %.9f\n",
               static_cast<long long>(ns / core::kNsPerSecond),
               static_cast<long long>(ns % core::kNsPerSecond), s.position.x(), s.position.y(),
               s.position.z(), std::sin(0.5 * s.yaw_rad), std::cos(0.5 * s.yaw_rad));
}

}  // namespace

TrackFiles track_files(const std::string& dir, const std::string& name) {
  const std::string base = (dir.empty() ? std::string(".") : dir) + "/" + name;
  return {base + ".pcap", base + ".gt.tum", base + ".info.json"};
}

TrackResult write_track(const SuiteSpec& suite, const TrackSpec& track, const std::string& dir,
                        std::uint64_t seed) {
  const auto wall0 = std::chrono::steady_clock::now();
  TrackResult r;
  const TrackFiles files = track_files(dir, track.name);
  const auto scene_spec = suite.scenes.find(track.scene);
  if (scene_spec == suite.scenes.end()) {
    r.error = track.name + ": no scene " + track.scene;
    return r;
  }
  std::string error;
  const auto scene = build_scene(scene_spec->second, track.uav, error);
  if (!scene) {
    r.error = track.name + ": " + error;
    return r;
  }
  const driver::DataType data_type = track.sensor.data_type.value_or(suite.data_type);
  const driver::PacketLayout& layout = driver::layout_of(data_type);
  if (layout.format == driver::PointFormat::imu) {
    r.error = "data type 6 (IMU) carries no points";
    return r;
  }
  SensorConfig sensor = suite.sensor;
  sensor.record_interval_ns = layout.record_interval_ns;
  sensor.returns = static_cast<int>(layout.returns_per_record);
  if (track.sensor.t0_ns) sensor.t0_ns = *track.sensor.t0_ns;
  const std::uint64_t track_seed_value = track_seed(seed, track.name);
  // Datagrams lost on the way draw from a stream of their own: the points stay the same.
  Rng datagram_loss(track_seed_value ^ 0x9E3779B97F4A7C15ULL);
  TrackSimulator sim(sensor, *scene, track_seed_value);
  VisibilityCounter visibility(*scene);

  driver::PcapWriter pcap(files.pcap);
  if (!pcap.ok()) {
    r.error = pcap.error();
    return r;
  }
  const auto duration_ns = static_cast<std::int64_t>(std::llround(track.duration_s * 1e9));
  const std::int64_t records =
      (duration_ns + sensor.record_interval_ns - 1) / sensor.record_interval_ns;
  const auto per_packet = static_cast<std::int64_t>(layout.records_per_packet);
  const std::int64_t packets = (records + per_packet - 1) / per_packet;
  std::array<core::Point, driver::kMaxPointsPerPacket> points{};
  std::array<std::uint8_t, driver::kMaxDataPacketSize> buf{};
  const std::size_t returns = layout.returns_per_record;
  for (std::int64_t p = 0; p < packets; ++p) {
    const std::int64_t k0 = p * per_packet;
    for (std::int64_t i = 0; i < per_packet; ++i) {
      const Firing f = sim.fire(k0 + i);
      visibility.add(sim.record_time_s(k0 + i), f);
      // Multi-return types: the first and second returns (sensor_model.hpp); a third stays empty.
      for (std::size_t j = 0; j < returns; ++j) {
        core::Point& slot = points[static_cast<std::size_t>(i) * returns + j];
        slot = j == 0 ? f.point : j == 1 ? f.second : core::Point{};
        slot.t_ns = f.point.t_ns;
      }
    }
    if (track.sensor.packet_loss > 0.0 && datagram_loss.uniform() < track.sensor.packet_loss) {
      ++r.packets_lost;
      continue;
    }
    const auto header =
        driver::make_packet_header(data_type, track.sensor.timestamp, sim.record_time_ns(k0));
    if (!header) {
      r.error = "packet header: " + std::string(driver::to_string(header.error()));
      return r;
    }
    const auto size = driver::encode_point_packet(
        buf, *header,
        std::span<const core::Point>(points.data(),
                                     static_cast<std::size_t>(per_packet) * returns));
    if (!size) {
      r.error = "packet: " + std::string(driver::to_string(size.error()));
      return r;
    }
    const driver::UdpDatagram d{kDeviceIp, kHostIp, kDevicePort, kDataPort,
                                std::span<const std::uint8_t>(buf.data(), *size)};
    const core::TimeNs last = sim.record_time_ns(k0 + per_packet - 1);
    if (!pcap.write(last - sensor.t0_ns + suite.capture_t0_ns + kSendDelayNs, d)) {
      r.error = files.pcap + ": write failed";
      return r;
    }
    ++r.packets;
  }
  pcap.flush();
  r.pcap_bytes = pcap.bytes_written();
  r.facts = visibility.finish();

  // Ground truth: the UAV's pose from t = 0 to the end of the track (also while it is hidden:
  // the truth is where it is, not whether it can be seen). No UAV: an empty file.
  File truth(std::fopen(files.truth.c_str(), "w"));
  if (!truth) {
    r.error = files.truth + ": cannot write";
    return r;
  }
  const Body* uav =
      scene->uav() >= 0 ? &scene->bodies()[static_cast<std::size_t>(scene->uav())] : nullptr;
  double min_range = 0.0, max_range = 0.0;
  if (uav != nullptr) {
    const auto lines =
        static_cast<std::int64_t>(std::floor(track.duration_s * suite.truth_rate_hz + 1e-9)) + 1;
    min_range = 1e300;
    for (std::int64_t i = 0; i < lines; ++i) {
      const std::int64_t offset = static_cast<std::int64_t>(
          std::llround(static_cast<double>(i) * 1e9 / suite.truth_rate_hz));
      const TrajectoryState s = uav->trajectory.state(static_cast<double>(offset) * 1e-9);
      write_tum_line(truth.get(), sensor.t0_ns + offset, s);
      min_range = std::min(min_range, s.position.norm());
      max_range = std::max(max_range, s.position.norm());
      ++r.truth_lines;
    }
  }
  if (std::fflush(truth.get()) != 0) {
    r.error = files.truth + ": write failed";
    return r;
  }

  File info(std::fopen(files.info.c_str(), "w"));
  if (!info) {
    r.error = files.info + ": cannot write";
    return r;
  }
  const SceneSpec& ss = scene_spec->second;
  const VisibilityFacts& v = r.facts;
  std::FILE* f = info.get();
  std::fprintf(f, "{\n  \"track\": %s,\n  \"suite\": %s,\n  \"description\": %s,\n",
               json_text(track.name).c_str(), json_text(suite.name).c_str(),
               json_text(track.description).c_str());
  std::fprintf(f, "  \"seed\": %llu,\n  \"track_seed\": %llu,\n",
               static_cast<unsigned long long>(seed),
               static_cast<unsigned long long>(track_seed_value));
  std::fprintf(
      f,
      "  \"duration_s\": %.3f,\n  \"sensor_t0_ns\": %lld,\n  \"capture_t0_ns\": %lld,\n"
      "  \"data_type\": %d,\n  \"record_interval_ns\": %lld,\n  \"scan_period_s\": %.3f,\n",
      track.duration_s, static_cast<long long>(sensor.t0_ns),
      static_cast<long long>(suite.capture_t0_ns), static_cast<int>(data_type),
      static_cast<long long>(sensor.record_interval_ns), VisibilityCounter::kScanS);
  std::fprintf(f,
               "  \"timestamp_type\": %d,\n  \"packet_loss\": %.4f,\n  \"packets_lost\": %llu,\n",
               static_cast<int>(track.sensor.timestamp), track.sensor.packet_loss,
               static_cast<unsigned long long>(r.packets_lost));
  std::fprintf(f,
               "  \"truth_rate_hz\": %.1f,\n  \"packets\": %llu,\n  \"firings\": %llu,\n"
               "  \"returns\": %llu,\n",
               suite.truth_rate_hz, static_cast<unsigned long long>(r.packets),
               static_cast<unsigned long long>(v.firings),
               static_cast<unsigned long long>(v.returns));
  if (uav != nullptr) {
    const TrajectoryState s0 = uav->trajectory.state(0.0);
    std::fprintf(f,
                 "  \"uav\": {\"present\": true, \"span_m\": %.3f, \"body_reflectivity\": %d, "
                 "\"rotor_reflectivity\": %d, \"max_speed_mps\": %.3f, \"range_min_m\": %.3f, "
                 "\"range_max_m\": %.3f, \"start\": [%.6f, %.6f, %.6f], "
                 "\"start_velocity\": [%.6f, %.6f, %.6f]},\n",
                 track.uav.shape.span_m, track.uav.shape.body_reflectivity,
                 track.uav.shape.rotor_reflectivity, uav->trajectory.max_speed_mps(), min_range,
                 max_range, s0.position.x(), s0.position.y(), s0.position.z(), s0.velocity.x(),
                 s0.velocity.y(), s0.velocity.z());
  } else {
    std::fprintf(f, "  \"uav\": {\"present\": false},\n");
  }
  if (v.first_visible_s)
    std::fprintf(f, "  \"first_visible_s\": %.3f,\n", *v.first_visible_s);
  else
    std::fprintf(f, "  \"first_visible_s\": null,\n");
  if (track.known_start_s) std::fprintf(f, "  \"known_start_s\": %.3f,\n", *track.known_start_s);
  std::fprintf(
      f, "  \"hidden_intervals_s\": %s,\n  \"occluded_intervals_s\": %s,\n",
      json_intervals(track.uav.present ? track.uav.hidden : std::vector<Interval>{}).c_str(),
      json_intervals(v.occluded).c_str());
  const double scans = track.duration_s / VisibilityCounter::kScanS;
  std::fprintf(f,
               "  \"uav_points\": {\"total\": %llu, \"per_scan_mean\": %.3f, \"per_scan_max\": %d, "
               "\"scans_with_points\": %llu},\n",
               static_cast<unsigned long long>(v.uav_points),
               scans > 0 ? static_cast<double>(v.uav_points) / scans : 0.0,
               v.max_uav_points_per_scan, static_cast<unsigned long long>(v.scans_with_uav_points));
  std::fprintf(
      f,
      "  \"scene\": {\"name\": %s, \"kind\": \"%s\", \"ground_z_m\": %.3f, \"poles\": %zu, "
      "\"boxes\": %zu, \"people\": %zu, \"movers\": %zu, \"primitives\": %zu},\n",
      json_text(ss.name).c_str(), ss.enclosure.hall ? "hall" : "field", ss.enclosure.ground_z,
      ss.poles.size(), ss.boxes.size(), ss.people.size(), ss.movers.size(),
      scene->primitive_count());
  std::fprintf(f, "  \"time_base\": \"seconds from the track start = sensor_t0_ns\"\n}\n");
  if (std::fflush(f) != 0) {
    r.error = files.info + ": write failed";
    return r;
  }
  r.simulate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.ok = true;
  return r;
}

}  // namespace uavtrack::horizon
