#pragma once
// LiDAR points out of ROS 1 messages, by the layout their definitions declare:
// - a Livox custom message (livox_ros_driver/CustomMsg and its versions): `timebase` (ns) and
//   `points[]` of a fixed-size point type with x, y, z and optionally offset_time (ns from
//   timebase), reflectivity and tag;
// - sensor_msgs/PointCloud2: x, y, z and optional intensity/reflectivity and per-point time
//   fields found by name in the message's own `fields` list, at their declared offsets and types.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/core/point.hpp"
#include "uavtrack/recording/ros_message_definition.hpp"
#include "uavtrack/recording/ros_message_value.hpp"

namespace uavtrack::recording {

enum class PointMessageKind { none, livox_custom, point_cloud2 };

// Which point message a schema describes (by its fields, not its name).
PointMessageKind point_message_kind(const MsgSchema& schema);

// Where a field of a fixed-size point lies.
struct PointFieldSlot {
  std::size_t offset = 0;
  Builtin type = Builtin::none;
};

struct CustomPointLayout {
  std::size_t point_size = 0;
  PointFieldSlot x, y, z;
  std::optional<PointFieldSlot> offset_time, reflectivity, tag;
  bool has_timestep = false;     // the version with `uint32 timestep` after timebase
  std::string describe() const;  // e.g. "19-byte points with offset_time, reflectivity, tag"
};
// The point layout of a Livox custom message schema; error says what is missing.
std::optional<CustomPointLayout> custom_point_layout(const MsgSchema& schema, std::string& error);

// A message's points decoded: per-point times where the message has them.
struct DecodedPoints {
  std::int64_t stamp_ns = 0;    // header.stamp (0 when the message has no header)
  std::int64_t base_ns = 0;     // custom message: timebase; cloud: header.stamp
  bool per_point_time = false;  // false: every point has base_ns (the caller spreads them)
  std::string time_note;        // how the point times were read, for the summary
};

// Appends the points of one custom message to out. false with error on a malformed message.
bool read_custom_msg(const MsgSchema& schema, const CustomPointLayout& layout,
                     std::span<const std::uint8_t> message, std::vector<core::Point>& out,
                     DecodedPoints& info, std::string& error);

// Appends the points of one PointCloud2 to out (the cloud's own fields decide the layout).
bool read_point_cloud2(const MsgSchema& schema, std::span<const std::uint8_t> message,
                       std::vector<core::Point>& out, DecodedPoints& info, std::string& error);

}  // namespace uavtrack::recording
