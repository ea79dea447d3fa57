#pragma once
// Poses out of ROS 1 messages, found by structure: the first geometry_msgs/Pose (position and
// orientation) or geometry_msgs/Transform (translation and rotation) in the message, stamped with
// its header. Covers PoseStamped (motion capture via vrpn_client_ros), PoseWithCovarianceStamped,
// Odometry and TransformStamped.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "uavtrack/recording/ros_message_definition.hpp"

namespace uavtrack::recording {

struct StampedPose {
  std::int64_t stamp_ns = 0;  // header.stamp; 0 when the message has no header
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// Whether the schema holds a pose this reader can take.
bool has_pose(const MsgSchema& schema);
bool read_pose(const MsgSchema& schema, std::span<const std::uint8_t> message, StampedPose& out,
               std::string& error);

}  // namespace uavtrack::recording
