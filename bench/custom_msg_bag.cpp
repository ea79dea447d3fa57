#include "custom_msg_bag.hpp"

#include <vector>

#include "recorded_points.hpp"
#include "uavtrack/recording/bag_writer.hpp"
#include "uavtrack/recording/ros_message_encoding.hpp"

namespace uavtrack::bench {

CustomMsgBagResult write_custom_msg_bag(const std::string& recording, const std::string& path,
                                        std::int64_t period_ns,
                                        recording::ChunkCompression compression) {
  CustomMsgBagResult r;
  recording::OpenedRecording opened = recording::open_recording(recording, {});
  if (!opened.source) {
    r.error = opened.error;
    return r;
  }
  recording::BagWriter bag(path, compression);
  const std::uint32_t conn = bag.add_topic(recording::livox_custom_msg_topic("/livox/lidar"));
  pipeline::RecordedPoints points(*opened.source);
  std::vector<core::Point> message;
  std::int64_t period = 0;
  const auto publish = [&] {
    if (message.empty()) return;
    const recording::RosHeader h{static_cast<std::uint32_t>(r.messages), message.front().t_ns,
                                 "livox_frame"};
    // Received just after its last point.
    bag.write(conn, message.back().t_ns + 1'000'000, recording::encode_custom_msg(h, message));
    ++r.messages;
    r.points += message.size();
    message.clear();
  };
  std::span<const core::Point> batch;
  while (points.next(batch)) {
    for (const core::Point& p : batch) {
      if (p.x == 0.0F && p.y == 0.0F && p.z == 0.0F) continue;
      const std::int64_t k = p.t_ns / period_ns;
      if (!message.empty() && k != period) publish();
      period = k;
      message.push_back(p);
    }
  }
  publish();
  if (!opened.source->error().empty()) r.error = opened.source->error();
  if (!bag.close() && r.error.empty()) r.error = bag.error();
  return r;
}

}  // namespace uavtrack::bench
