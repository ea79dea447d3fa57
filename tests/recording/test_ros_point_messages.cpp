#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "uavtrack/recording/bag_recording.hpp"
#include "uavtrack/recording/ros_message_encoding.hpp"
#include "uavtrack/recording/ros_point_messages.hpp"

using namespace uavtrack;
using namespace uavtrack::recording;

namespace {
std::vector<core::Point> three_points() {
  std::vector<core::Point> p(3);
  for (int i = 0; i < 3; ++i) {
    p[i].x = 1.5F + i;
    p[i].y = -2.25F;
    p[i].z = 0.125F * i;
    p[i].reflectivity = static_cast<std::uint8_t>(10 + i);
    p[i].tag = static_cast<std::uint8_t>(i);
    p[i].t_ns = 1'000'000'000'000 + 4167 * i;
  }
  return p;
}

void put_f32(std::vector<std::uint8_t>& v, float f) {
  std::uint8_t b[4];
  std::memcpy(b, &f, 4);
  v.insert(v.end(), b, b + 4);
}
void put_u32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) v.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
}

// sensor_msgs/PointCloud2 as a bag stores its definition (with one of PointField's constants).
ParsedSchema point_cloud2_schema() {
  return parse_message_definition(
      "sensor_msgs/PointCloud2",
      "Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\n"
      "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n===\n"
      "MSG: std_msgs/Header\nuint32 seq\ntime stamp\nstring frame_id\n===\n"
      "MSG: sensor_msgs/PointField\nuint8 INT8=1\nstring name\nuint32 offset\nuint8 datatype\n"
      "uint32 count\n");
}

struct CloudField {
  const char* name;
  std::uint32_t offset;
  std::uint8_t datatype;
};

// A cloud's bytes up to its fields: header (seq 1, the stamp, frame_id ""), height 1, width.
std::vector<std::uint8_t> cloud_header(std::uint32_t stamp_s, std::uint32_t stamp_ns,
                                       std::uint32_t width, std::vector<CloudField> fields) {
  std::vector<std::uint8_t> m;
  put_u32(m, 1);
  put_u32(m, stamp_s);
  put_u32(m, stamp_ns);
  put_u32(m, 0);  // frame_id ""
  put_u32(m, 1);  // height
  put_u32(m, width);
  put_u32(m, static_cast<std::uint32_t>(fields.size()));
  for (const CloudField& f : fields) {
    put_u32(m, static_cast<std::uint32_t>(std::strlen(f.name)));
    m.insert(m.end(), f.name, f.name + std::strlen(f.name));
    put_u32(m, f.offset);
    m.push_back(f.datatype);
    put_u32(m, 1);
  }
  return m;
}
}  // namespace

TEST_CASE("a custom message's points come back with timebase + offset_time") {
  const BagTopic t = livox_custom_msg_topic("/livox/lidar");
  const ParsedSchema p = parse_message_definition(t.type, t.definition);
  REQUIRE(p.error.empty());
  REQUIRE(point_message_kind(p.schema) == PointMessageKind::livox_custom);
  std::string error;
  const auto layout = custom_point_layout(p.schema, error);
  REQUIRE(layout);
  CHECK(layout->offset_time);
  const auto in = three_points();
  const auto bytes = encode_custom_msg({5, in[0].t_ns, "livox_frame"}, in);
  std::vector<core::Point> out;
  DecodedPoints info;
  REQUIRE(read_custom_msg(p.schema, *layout, bytes, out, info, error));
  REQUIRE(out.size() == 3);
  CHECK(info.per_point_time);
  for (int i = 0; i < 3; ++i) {
    CHECK(out[i].x == in[i].x);
    CHECK(out[i].y == in[i].y);
    CHECK(out[i].z == in[i].z);
    CHECK(out[i].reflectivity == in[i].reflectivity);
    CHECK(out[i].tag == in[i].tag);
    CHECK(out[i].t_ns == in[i].t_ns);
  }
  // The same bytes one short: the message is malformed, and the error says where.
  out.clear();
  CHECK_FALSE(read_custom_msg(p.schema, *layout, std::span(bytes).first(bytes.size() - 1), out,
                              info, error));
  CHECK_THAT(error, Catch::Contains("points"));
}

TEST_CASE("an older CustomPoint without offset_time and tag is read by its own definition") {
  const std::string def =
      "Header header\nuint64 timebase\nuint32 point_num\nuint8 lidar_id\nuint8[3] rsvd\n"
      "CustomPoint[] points\n===\nMSG: std_msgs/Header\nuint32 seq\ntime stamp\n"
      "string frame_id\n===\nMSG: livox_ros_driver/CustomPoint\nfloat32 x\nfloat32 y\n"
      "float32 z\nuint8 reflectivity\nuint8 line\n";
  const ParsedSchema p = parse_message_definition("livox_ros_driver/CustomMsg", def);
  REQUIRE(p.error.empty());
  std::string error;
  const auto layout = custom_point_layout(p.schema, error);
  REQUIRE(layout);
  CHECK(layout->point_size == 14u);
  CHECK_FALSE(layout->offset_time);
  CHECK_FALSE(layout->tag);
  // seq 0, stamp (7 s, 0), frame_id "", timebase 7e9, point_num 1, lidar 0, rsvd, one point.
  std::vector<std::uint8_t> m;
  put_u32(m, 0);
  put_u32(m, 7);
  put_u32(m, 0);
  put_u32(m, 0);
  const std::uint64_t timebase = 7'000'000'000ULL;
  for (int i = 0; i < 8; ++i) m.push_back(static_cast<std::uint8_t>(timebase >> (8 * i)));
  put_u32(m, 1);
  m.insert(m.end(), {0, 0, 0, 0});
  put_u32(m, 1);
  put_f32(m, 1.0F);
  put_f32(m, 2.0F);
  put_f32(m, 3.0F);
  m.insert(m.end(), {200, 4});
  std::vector<core::Point> out;
  DecodedPoints info;
  REQUIRE(read_custom_msg(p.schema, *layout, m, out, info, error));
  REQUIRE(out.size() == 1);
  CHECK_FALSE(info.per_point_time);
  CHECK(info.base_ns == 7'000'000'000);
  CHECK(out[0].z == 3.0F);
  CHECK(out[0].reflectivity == 200);
  CHECK(out[0].tag == 0);
}

TEST_CASE("a PointCloud2 is read by the fields it declares") {
  const ParsedSchema p = point_cloud2_schema();
  REQUIRE(p.error.empty());
  REQUIRE(point_message_kind(p.schema) == PointMessageKind::point_cloud2);
  // Two points laid out z, y, x (float32 at 8, 4, 0 reversed) and a uint32 't' in ns from the
  // stamp.
  std::vector<std::uint8_t> m =
      cloud_header(100, 500, 2, {{"z", 0, 7}, {"y", 4, 7}, {"x", 8, 7}, {"t", 12, 6}});
  m.push_back(0);  // little-endian
  put_u32(m, 16);  // point_step
  put_u32(m, 32);  // row_step
  put_u32(m, 32);  // data bytes
  for (int i = 0; i < 2; ++i) {
    put_f32(m, 3.0F + i);
    put_f32(m, 2.0F + i);
    put_f32(m, 1.0F + i);
    put_u32(m, 1000u * static_cast<std::uint32_t>(i));
  }
  m.push_back(1);
  std::vector<core::Point> out;
  DecodedPoints info;
  std::string error;
  REQUIRE(read_point_cloud2(p.schema, m, out, info, error));
  REQUIRE(out.size() == 2);
  CHECK(out[1].x == 2.0F);
  CHECK(out[1].y == 3.0F);
  CHECK(out[1].z == 4.0F);
  CHECK(info.per_point_time);
  CHECK(out[0].t_ns == 100'000'000'500);
  CHECK(out[1].t_ns == 100'000'001'500);
  CHECK_THAT(info.time_note, Catch::Contains("'t'") && Catch::Contains("ns from the stamp"));
  // Declaring the cloud big-endian is refused, not misread.
  m[m.size() - 1 - 32 - 4 - 4 - 4 - 1] = 1;
  out.clear();
  CHECK_FALSE(read_point_cloud2(p.schema, m, out, info, error));
  CHECK_THAT(error, Catch::Contains("big-endian"));
}

TEST_CASE("a PointCloud2 point whose time leaves int64 is dropped, not overflowed") {
  const ParsedSchema p = point_cloud2_schema();
  REQUIRE(p.error.empty());
  // Three points: x, y, z float32 and a float64 'timestamp' in absolute ns (decided on the first
  // point); the second point's time is 5e180 ns, the third's NaN.
  std::vector<std::uint8_t> m =
      cloud_header(100, 0, 3, {{"x", 0, 7}, {"y", 4, 7}, {"z", 8, 7}, {"timestamp", 12, 8}});
  m.push_back(0);  // little-endian
  put_u32(m, 20);  // point_step
  put_u32(m, 60);  // row_step
  put_u32(m, 60);  // data bytes
  for (const double t : {100.0e9 + 250.0, 5e180, std::nan("")}) {
    put_f32(m, 1.0F);
    put_f32(m, 2.0F);
    put_f32(m, 3.0F);
    std::uint8_t b[8];
    std::memcpy(b, &t, 8);
    m.insert(m.end(), b, b + 8);
  }
  m.push_back(1);
  std::vector<core::Point> out;
  DecodedPoints info;
  std::string error;
  REQUIRE(read_point_cloud2(p.schema, m, out, info, error));
  REQUIRE(out.size() == 3);
  CHECK_THAT(info.time_note, Catch::Contains("absolute ns"));
  CHECK(out[0].t_ns == 100'000'000'250);
  CHECK(out[0].x == 1.0F);
  for (int i : {1, 2}) {
    CHECK(std::isnan(out[i].x));
    CHECK(out[i].t_ns == 100'000'000'000);  // the stamp: the scan assembler still orders it
  }
}
