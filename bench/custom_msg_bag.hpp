#pragma once
// Writes a recording's points as a ROS 1 bag of livox_ros_driver/CustomMsg, the way the ROS driver
// publishes them: one message per period of sensor time, (0, 0, 0) returns left out, float32
// metres, offset_time from each message's first point. For benchmarks and comparisons.

#include <cstdint>
#include <string>

#include "uavtrack/recording/chunk_codec.hpp"

namespace uavtrack::bench {

struct CustomMsgBagResult {
  std::string error;
  std::uint64_t messages = 0;
  std::uint64_t points = 0;
};

CustomMsgBagResult write_custom_msg_bag(const std::string& recording, const std::string& bag,
                                        std::int64_t period_ns,
                                        recording::ChunkCompression compression);

}  // namespace uavtrack::bench
