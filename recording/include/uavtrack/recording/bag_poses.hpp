#pragma once
// Ground truth from a bag: every pose on one topic (motion capture as PoseStamped, or any message
// holding a Pose or Transform), with the bag's receive times for the clock-offset estimate.

#include <optional>
#include <string>
#include <vector>

#include "uavtrack/recording/ros_pose_messages.hpp"

namespace uavtrack::recording {

struct BagPoses {
  std::vector<StampedPose> poses;  // in bag order, stamped with header.stamp
  std::string type;                // the topic's message type
  // Smallest (receive time - header.stamp) over the first messages.
  std::optional<std::int64_t> receive_minus_stamp_ns;
  std::string error;  // the file and place; poses before damage are kept
};

BagPoses read_bag_poses(const std::string& path, const std::string& topic);

}  // namespace uavtrack::recording
