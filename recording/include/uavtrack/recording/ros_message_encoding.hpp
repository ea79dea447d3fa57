#pragma once
// Serializing the ROS 1 messages this program writes into bags: Livox custom messages (for
// converting captures and for tests), geometry_msgs/PoseWithCovarianceStamped,
// nav_msgs/Odometry and geometry_msgs/PoseStamped. The definitions are given field by field
// (comments left out: a message's md5sum depends on its fields only).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/core/point.hpp"
#include "uavtrack/recording/bag_writer.hpp"

namespace uavtrack::recording {

BagTopic livox_custom_msg_topic(const std::string& topic);
BagTopic pose_with_covariance_stamped_topic(const std::string& topic);
BagTopic odometry_topic(const std::string& topic);
BagTopic pose_stamped_topic(const std::string& topic);

struct RosHeader {
  std::uint32_t seq = 0;
  std::int64_t stamp_ns = 0;
  std::string frame_id;
};

// livox_ros_driver/CustomMsg (offset_time, x, y, z, reflectivity, tag, line); timebase is the
// first point's time and offset_time = t - timebase.
std::vector<std::uint8_t> encode_custom_msg(const RosHeader& h, std::span<const core::Point> points,
                                            std::uint8_t lidar_id = 0);

using Covariance6 = Eigen::Matrix<double, 6, 6>;
std::vector<std::uint8_t> encode_pose_with_covariance_stamped(const RosHeader& h,
                                                              const Eigen::Vector3d& p,
                                                              const Eigen::Quaterniond& q,
                                                              const Covariance6& pose_cov);
std::vector<std::uint8_t> encode_odometry(const RosHeader& h, const std::string& child_frame,
                                          const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                          const Covariance6& pose_cov, const Eigen::Vector3d& v,
                                          const Eigen::Vector3d& w, const Covariance6& twist_cov);
std::vector<std::uint8_t> encode_pose_stamped(const RosHeader& h, const Eigen::Vector3d& p,
                                              const Eigen::Quaterniond& q);

}  // namespace uavtrack::recording
