#include <catch2/catch.hpp>

#include "uavtrack/recording/ros_message_definition.hpp"

using namespace uavtrack::recording;

namespace {
// livox_ros_driver's CustomMsg as a bag stores it: the message, then each type it uses.
const std::string kCustom = R"(# Livox publish pointcloud msg format.
Header header             # ROS standard message header
uint64 timebase           # The time of first point
uint32 point_num
uint8  lidar_id
uint8[3]  rsvd            # Reserved use
CustomPoint[] points
================================================================================
MSG: std_msgs/Header
uint32 seq
time stamp
string frame_id
================================================================================
MSG: livox_ros_driver/CustomPoint
uint32 offset_time      # offset time relative to the base time
float32 x
float32 y
float32 z
uint8 reflectivity
uint8 tag
uint8 line
)";
}  // namespace

TEST_CASE("a connection's definition gives every type with fields, arrays and sizes") {
  const ParsedSchema p = parse_message_definition("livox_ros_driver/CustomMsg", kCustom);
  REQUIRE(p.error.empty());
  const MsgType& root = p.schema.root_type();
  REQUIRE(root.fields.size() == 6);
  CHECK(root.fields[0].type_name == "std_msgs/Header");  // "Header" means std_msgs/Header
  CHECK(root.fields[1].builtin == Builtin::uint64);
  CHECK(root.fields[4].array == 3);
  CHECK(root.fields[5].array == 0);
  CHECK(root.fields[5].type_name == "livox_ros_driver/CustomPoint");  // the message's package
  CHECK_FALSE(root.fixed_size);  // a string and a variable array
  const MsgType* point = p.schema.find("livox_ros_driver/CustomPoint");
  REQUIRE(point);
  CHECK(point->fixed_size == 19u);  // 4 + 3 x 4 + 3
  CHECK(p.schema.offset_of(*point, "x") == 4u);
  CHECK(p.schema.offset_of(*point, "tag") == 17u);
  CHECK_FALSE(p.schema.offset_of(root, "points"));  // after a string: no fixed offset
}

TEST_CASE("constants are skipped, undefined types and bad lines are errors") {
  ParsedSchema p = parse_message_definition(
      "sensor_msgs/PointField", "uint8 INT8 = 1\nuint8 FLOAT32=7\nstring name\nuint32 offset\n");
  REQUIRE(p.error.empty());
  CHECK(p.schema.root_type().fields.size() == 2);

  p = parse_message_definition("a/B", "Header header\nuint32 n\n");
  CHECK_THAT(p.error, Catch::Contains("std_msgs/Header") && Catch::Contains("not defined"));
  p = parse_message_definition("a/B", "uint32\n");
  CHECK_THAT(p.error, Catch::Contains("line 1"));
  p = parse_message_definition("a/B", "uint8[x] bad\n");
  CHECK_THAT(p.error, Catch::Contains("bad array length"));
}
