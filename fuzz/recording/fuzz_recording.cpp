// libFuzzer target: the recording parsers. Any bytes as a ROS 1 bag (records, chunks through
// libbz2/liblz4, connections' message definitions, CustomMsg/PointCloud2/pose messages) and as a
// Livox Viewer .lvx: no crash, no read past a buffer, no endless loop.

#include <cstdint>
#include <map>
#include <vector>

#include "uavtrack/recording/bag_reader.hpp"
#include "uavtrack/recording/bag_recording.hpp"
#include "uavtrack/recording/byte_stream.hpp"
#include "uavtrack/recording/lvx_reader.hpp"
#include "uavtrack/recording/ros_pose_messages.hpp"

using namespace uavtrack::recording;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  {
    MemoryByteStream in(bytes);
    BagReader reader(in, "fuzz.bag");
    if (reader.open()) {
      BagIndex index;
      reader.read_index(index);
      std::map<std::uint32_t, ConnectionSchema> schemas;
      std::vector<uavtrack::core::Point> points;
      BagMessage m;
      while (reader.next(m) == BagReader::Next::message) {
        const auto c = reader.connections().find(m.conn);
        if (c == reader.connections().end()) continue;
        auto s = schemas.emplace(m.conn, schema_of(c->second)).first;
        if (!s->second.parsed.error.empty()) continue;
        const MsgSchema& schema = s->second.parsed.schema;
        points.clear();
        DecodedPoints info;
        std::string error;
        if (s->second.custom)
          read_custom_msg(schema, *s->second.custom, m.data, points, info, error);
        if (s->second.points == PointMessageKind::point_cloud2)
          read_point_cloud2(schema, m.data, points, info, error);
        StampedPose pose;
        if (has_pose(schema)) read_pose(schema, m.data, pose, error);
      }
    }
  }
  {
    MemoryByteStream in(bytes);
    LvxReader reader(in, "fuzz.lvx");
    if (reader.open()) {
      LvxPackage p;
      while (reader.next(p) == LvxReader::Next::package) {
      }
    }
  }
  return 0;
}
