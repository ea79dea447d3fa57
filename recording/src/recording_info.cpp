#include "uavtrack/recording/recording_info.hpp"

#include <array>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "uavtrack/driver/data_packet.hpp"
#include "uavtrack/driver/pcap_reader.hpp"
#include "uavtrack/driver/udp_frame.hpp"
#include "uavtrack/recording/bag_reader.hpp"
#include "uavtrack/recording/bag_recording.hpp"
#include "uavtrack/recording/lvx_reader.hpp"

namespace uavtrack::recording {

namespace {

const char* timestamp_type_name(std::uint8_t t) {
  switch (t) {
    case 0:
      return "0 (no sync: ns since power-on)";
    case 1:
      return "1 (PTP)";
    case 2:
      return "2 (reserved)";
    case 3:
      return "3 (GPS: UTC)";
    case 4:
      return "4 (PPS)";
    default:
      return "unknown";
  }
}

std::string seconds(std::int64_t ns) {
  char b[40];
  std::snprintf(b, sizeof b, "%.3f s", static_cast<double>(ns) * 1e-9);
  return b;
}

// Counts of Livox SDK data packets: data types, timestamp types, the sensor-time range.
struct PacketStats {
  std::uint64_t packets = 0, undecodable = 0;
  std::array<std::uint64_t, driver::kDataTypeCount> by_type{};
  std::set<std::uint8_t> timestamp_types;
  std::int64_t first_ns = 0, last_ns = 0;
  bool any_time = false;

  void add(std::span<const std::uint8_t> packet) {
    const auto h = driver::decode_packet_header(packet);
    if (!h) {
      ++undecodable;
      return;
    }
    ++packets;
    ++by_type[static_cast<std::size_t>(h->data_type)];
    timestamp_types.insert(static_cast<std::uint8_t>(h->timestamp_type));
    const auto t = driver::decode_timestamp(h->timestamp_type, h->timestamp);
    if (!t) return;
    if (!any_time) first_ns = *t;
    last_ns = *t;
    any_time = true;
  }

  void print(std::ostream& o, const char* indent) const {
    o << indent << "data packets " << packets;
    if (undecodable > 0) o << " (" << undecodable << " not decodable as data packets)";
    o << ":";
    for (std::size_t i = 0; i < by_type.size(); ++i)
      if (by_type[i] > 0) o << " type " << i << " x " << by_type[i];
    o << "\n" << indent << "timestamp type";
    for (auto t : timestamp_types) o << " " << timestamp_type_name(t);
    if (timestamp_types.empty()) o << " -";
    o << "\n";
    if (any_time)
      o << indent << "sensor time " << seconds(first_ns) << " .. " << seconds(last_ns) << " ("
        << seconds(last_ns - first_ns) << ")\n";
  }
};

RecordingInfo pcap_info(const std::string& path, const RecordingOptions& opt, RecordingKind k) {
  RecordingInfo info;
  driver::PcapReader reader(path);
  if (!reader.ok()) {
    info.error = reader.error();
    return info;
  }
  std::ostringstream o;
  o << "kind      " << to_string(k) << " (link type " << reader.link_type() << ")\n";
  struct Stream {
    std::uint64_t datagrams = 0;
    PacketStats stats;
  };
  std::map<std::string, Stream> streams;
  std::uint64_t records = 0, not_udp = 0;
  std::int64_t first = 0, last = 0;
  driver::PcapRecord r;
  driver::PcapReader::Next n;
  while ((n = reader.next(r)) == driver::PcapReader::Next::record) {
    if (records++ == 0) first = r.t_ns;
    last = r.t_ns;
    const auto udp = driver::extract_udp(reader.link_type(), r.bytes);
    if (!udp) {
      ++not_udp;
      continue;
    }
    char key[64];
    const std::uint32_t ip = udp->src_ip;
    std::snprintf(key, sizeof key, "%u.%u.%u.%u:%u -> port %u", ip >> 24, (ip >> 16) & 0xFF,
                  (ip >> 8) & 0xFF, ip & 0xFF, udp->src_port, udp->dst_port);
    Stream& s = streams[key];
    ++s.datagrams;
    if (udp->dst_port == opt.filter.data_port) s.stats.add(udp->payload);
  }
  if (n == driver::PcapReader::Next::error) info.error = reader.error();
  o << "records   " << records << " (" << not_udp << " not UDP over IPv4)\n";
  o << "duration  " << seconds(last - first) << " of capture time\n";
  o << "streams   " << streams.size() << " UDP flows (data port " << opt.filter.data_port << ")\n";
  for (const auto& [key, s] : streams) {
    o << "  " << key << ": " << s.datagrams << " datagrams\n";
    if (s.stats.packets + s.stats.undecodable > 0) s.stats.print(o, "    ");
  }
  info.text = o.str();
  return info;
}

// The file's error in info when it cannot be opened.
bool opened(const FileByteStream& file, RecordingInfo& info) {
  if (file.ok()) return true;
  info.error = file.error();
  info.cannot_open = true;
  return false;
}

RecordingInfo lvx_info(const std::string& path) {
  RecordingInfo info;
  FileByteStream file(path);
  if (!opened(file, info)) return info;
  LvxReader reader(file, path);
  std::ostringstream o;
  if (!reader.open()) {
    info.error = reader.error();
    return info;
  }
  const LvxHeader& h = reader.header();
  char b[200];
  o << "kind      " << to_string(RecordingKind::lvx) << ", format version " << int{h.version[0]}
    << "." << int{h.version[1]} << "." << int{h.version[2]} << "." << int{h.version[3]} << ", "
    << h.frame_duration_ms << " ms frames\n";
  o << "devices   " << h.devices.size() << "\n";
  for (const LvxDevice& d : h.devices) {
    std::snprintf(b, sizeof b,
                  "  device %d: %s (type %d), broadcast code '%s'%s%s; extrinsics %s: roll %.3f, "
                  "pitch %.3f, yaw %.3f deg, x %.3f, y %.3f, z %.3f m\n",
                  d.index, device_type_name(d.type), d.type, d.lidar_code.c_str(),
                  d.hub_code.empty() ? "" : ", hub ", d.hub_code.c_str(),
                  d.extrinsic_enabled ? "enabled" : "disabled", d.roll_deg, d.pitch_deg, d.yaw_deg,
                  d.x_m, d.y_m, d.z_m);
    o << b;
  }
  std::map<int, PacketStats> by_device;
  LvxPackage p;
  LvxReader::Next n;
  while ((n = reader.next(p)) == LvxReader::Next::package) by_device[p.device].add(p.packet);
  if (n == LvxReader::Next::error) info.error = reader.error();
  const auto& c = reader.counters();
  o << "frames    " << c.frames << " ("
    << seconds(static_cast<std::int64_t>(c.frames) * h.frame_duration_ms * 1'000'000) << "), "
    << c.packages << " packages\n";
  for (const auto& [dev, s] : by_device) {
    o << "  device " << dev << ":\n";
    s.print(o, "    ");
  }
  info.text = o.str();
  return info;
}

RecordingInfo bag_info(const std::string& path) {
  RecordingInfo info;
  FileByteStream file(path);
  if (!opened(file, info)) return info;
  BagReader reader(file, path);
  if (!reader.open()) {
    info.error = reader.error();
    return info;
  }
  std::ostringstream o;
  const bool indexed = reader.indexed();
  BagIndex index;
  if (indexed) reader.read_index(index);
  struct Topic {
    std::uint64_t messages = 0;
    std::int64_t first = 0, last = 0;
    std::string first_points;  // the first message's points and how their times were read
  };
  std::map<std::uint32_t, Topic> topics;
  std::map<std::uint32_t, ConnectionSchema> schemas;
  std::int64_t first = 0, last = 0;
  bool any = false;
  BagMessage m;
  BagReader::Next n;
  std::vector<core::Point> pts;
  while ((n = reader.next(m)) == BagReader::Next::message) {
    Topic& t = topics[m.conn];
    if (t.messages++ == 0) t.first = m.time_ns;
    t.last = m.time_ns;
    if (!any) first = m.time_ns;
    first = std::min(first, m.time_ns);
    last = std::max(last, m.time_ns);
    any = true;
    if (t.messages != 1) continue;
    const auto c = reader.connections().find(m.conn);
    if (c == reader.connections().end()) continue;
    auto s = schemas.emplace(m.conn, schema_of(c->second)).first;
    if (!s->second.parsed.error.empty()) {
      t.first_points = "message definition not readable: " + s->second.parsed.error;
      continue;
    }
    if (s->second.points == PointMessageKind::none) continue;
    pts.clear();
    DecodedPoints d;
    std::string why;
    const bool ok =
        s->second.points == PointMessageKind::livox_custom
            ? (s->second.custom &&
               read_custom_msg(s->second.parsed.schema, *s->second.custom, m.data, pts, d, why))
            : read_point_cloud2(s->second.parsed.schema, m.data, pts, d, why);
    t.first_points =
        ok ? describe_point_schema(c->second, s->second) + "; first message " +
                 std::to_string(pts.size()) + " points, times: " + d.time_note
           : "first message not readable: " + (why.empty() ? s->second.layout_error : why);
  }
  if (n == BagReader::Next::error) info.error = reader.error();
  const auto& cnt = reader.counters();
  o << "kind      " << to_string(RecordingKind::ros1_bag) << " (format 2.0), "
    << (indexed ? "indexed" : "no index (read front to back)")
    << (cnt.unfinished_chunk ? ", a chunk left open by the recorder" : "") << "\n";
  o << "chunks   ";
  for (std::size_t i = 0; i < 3; ++i)
    o << " " << cnt.chunks[i] << " " << to_string(static_cast<ChunkCompression>(i));
  o << "\n";
  o << "duration  " << seconds(last - first) << " of receive time, " << cnt.messages
    << " messages\n";
  o << "topics    " << reader.connections().size() << " connections\n";
  for (const auto& [id, c] : reader.connections()) {
    const Topic& t = topics[id];
    o << "  " << c.topic << "  " << c.type << "  " << t.messages << " messages";
    if (indexed && index.messages.count(id) && index.messages.at(id) != t.messages)
      o << " (the index counts " << index.messages.at(id) << ")";
    if (t.messages > 1) {
      char b[80];
      std::snprintf(
          b, sizeof b, ", %.1f Hz",
          static_cast<double>(t.messages - 1) / (static_cast<double>(t.last - t.first) * 1e-9));
      o << b;
    }
    o << "\n";
    if (!t.first_points.empty()) o << "    " << t.first_points << "\n";
    o << "    md5sum " << c.md5sum << "\n";
  }
  info.text = o.str();
  return info;
}

}  // namespace

RecordingInfo describe_recording(const std::string& path, const RecordingOptions& options) {
  const SniffedKind k = sniff_kind(path);
  if (!k.error.empty()) {
    RecordingInfo info;
    info.error = k.error;
    info.cannot_open = true;
    return info;
  }
  RecordingInfo info;
  switch (k.kind) {
    case RecordingKind::pcap:
    case RecordingKind::pcapng:
      info = pcap_info(path, options, k.kind);
      break;
    case RecordingKind::ros1_bag:
      info = bag_info(path);
      break;
    case RecordingKind::lvx:
      info = lvx_info(path);
      break;
    case RecordingKind::unknown:
      info.error = path +
                   ": byte 0: not a recording this program reads (pcap, pcapng, ROS 1 "
                   "bag or Livox Viewer .lvx)";
      return info;
  }
  info.text = "file      " + path + "\n" + info.text;
  return info;
}

}  // namespace uavtrack::recording
