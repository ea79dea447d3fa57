#include "uavtrack/recording/bag_poses.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "uavtrack/recording/bag_reader.hpp"
#include "uavtrack/recording/byte_stream.hpp"

namespace uavtrack::recording {

namespace {
constexpr std::size_t kOffsetMessages = 50;
}

BagPoses read_bag_poses(const std::string& path, const std::string& topic) {
  BagPoses out;
  FileByteStream file(path);
  if (!file.ok()) {
    out.error = file.error();
    return out;
  }
  BagReader reader(file, path);
  if (!reader.open()) {
    out.error = reader.error();
    return out;
  }
  std::map<std::uint32_t, ParsedSchema> schemas;
  std::set<std::string> topics;
  BagMessage m;
  BagReader::Next n;
  while ((n = reader.next(m)) == BagReader::Next::message) {
    const auto c = reader.connections().find(m.conn);
    if (c == reader.connections().end()) continue;
    topics.insert(c->second.topic);
    if (c->second.topic != topic) continue;
    auto s = schemas.find(m.conn);
    if (s == schemas.end())
      s = schemas.emplace(m.conn, parse_message_definition(c->second.type, c->second.definition))
              .first;
    out.type = c->second.type;
    const auto place = [&] {
      return path + ": byte " + std::to_string(m.offset) + ": " + topic + " message " +
             std::to_string(out.poses.size() + 1) + ": ";
    };
    if (!s->second.error.empty()) {
      out.error = place() + "the message definition of " + c->second.type +
                  " cannot be read: " + s->second.error;
      return out;
    }
    if (!has_pose(s->second.schema)) {
      out.error = place() + c->second.type + " holds no pose (position and orientation)";
      return out;
    }
    StampedPose p;
    std::string why;
    if (!read_pose(s->second.schema, m.data, p, why)) {
      out.error = place() + why;
      return out;
    }
    if (p.stamp_ns == 0) p.stamp_ns = m.time_ns;  // no header: the receive time
    if (out.poses.size() < kOffsetMessages) {
      const std::int64_t d = m.time_ns - p.stamp_ns;
      out.receive_minus_stamp_ns = std::min(out.receive_minus_stamp_ns.value_or(d), d);
    }
    out.poses.push_back(p);
  }
  if (n == BagReader::Next::error) {
    out.error = reader.error();
    return out;
  }
  if (out.poses.empty()) {
    std::string list;
    for (const auto& t : topics) list += (list.empty() ? "" : ", ") + t;
    out.error = path + ": no message on truth topic " + topic +
                " (topics: " + (list.empty() ? std::string("none") : list) + ")";
  }
  return out;
}

}  // namespace uavtrack::recording
