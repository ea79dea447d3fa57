#pragma once
// A ROS 1 bag as a recorded source: the LiDAR topic's messages (a Livox custom message or
// sensor_msgs/PointCloud2, layout read from each connection's message definition) as points with
// their sensor times. A message without per-point times has its points spread over its period (to
// the next message's time) in their order, and the summary says so.

#include <map>
#include <optional>
#include <vector>

#include "uavtrack/recording/bag_reader.hpp"
#include "uavtrack/recording/byte_stream.hpp"
#include "uavtrack/recording/recorded_source.hpp"
#include "uavtrack/recording/ros_point_messages.hpp"

namespace uavtrack::recording {

// What a connection's definition gives a reader; parsed once per connection.
struct ConnectionSchema {
  ParsedSchema parsed;
  PointMessageKind points = PointMessageKind::none;
  std::optional<CustomPointLayout> custom;
  std::string layout_error;  // a point message whose point layout cannot be read
};
ConnectionSchema schema_of(const BagConnection& c);
// "livox_ros_driver/CustomMsg" and the like, for messages.
std::string describe_point_schema(const BagConnection& c, const ConnectionSchema& s);

class BagRecording final : public RecordedSource {
 public:
  BagRecording(const std::string& path, const std::string& topic);
  bool ok() const { return error_.empty(); }
  bool cannot_open() const { return !file_.ok(); }
  bool topic_is_usage_error() const { return usage_error_; }

  RecordingKind kind() const override { return RecordingKind::ros1_bag; }
  bool next(RecordedItem& item) override;
  const std::string& error() const override { return error_; }
  double progress() const override { return reader_.progress(); }
  std::string describe() const override;

  const std::string& topic() const { return topic_; }
  // Smallest (receive time - last point time) over the first messages: the bag's clock minus the
  // LiDAR's, plus the shortest delivery delay.
  std::optional<std::int64_t> receive_minus_sensor_ns() const { return receive_minus_sensor_; }

 private:
  bool choose_topic_from_index(const std::string& topic);
  bool selected(const BagConnection& c);
  const ConnectionSchema& schema(const BagConnection& c);
  bool fail_at(const BagMessage& m, const std::string& what);
  void spread(std::vector<core::Point>& pts, std::int64_t from_ns, std::int64_t to_ns);

  std::string path_;
  FileByteStream file_;
  BagReader reader_;
  BagIndex index_;
  std::string topic_;  // the chosen topic (empty until chosen in an unindexed bag)
  bool usage_error_ = false;
  std::map<std::uint32_t, ConnectionSchema> schemas_;
  std::string error_;

  std::vector<core::Point> points_, held_;  // held_: a message waiting for the next one's time
  bool holding_ = false;
  std::int64_t held_base_ns_ = 0, held_record_ns_ = 0, last_period_ns_ = 0;
  bool drained_ = false;

  std::uint64_t messages_ = 0, points_out_ = 0, other_messages_ = 0, spread_messages_ = 0;
  std::map<std::string, std::uint64_t> other_topics_;
  std::string schema_note_, time_note_;
  std::optional<std::int64_t> receive_minus_sensor_;
};

}  // namespace uavtrack::recording
