#pragma once
// A state sink that writes a ROS 1 bag a ROS user can open in their own tools: every state with an
// estimate as geometry_msgs/PoseWithCovarianceStamped and nav_msgs/Odometry (stamped with sensor
// time, in the sensor frame), and the ground truth as geometry_msgs/PoseStamped when given.

#include <string>
#include <vector>

#include "state_sink.hpp"
#include "uavtrack/core/trajectory_error.hpp"
#include "uavtrack/recording/bag_writer.hpp"

namespace uavtrack::pipeline {

struct BagStateTopics {
  std::string pose = "/uavtrack/pose";
  std::string odometry = "/uavtrack/odometry";
  std::string truth = "/uavtrack/truth";
  std::string frame_id = "livox_frame";  // the sensor frame
};

class BagStateWriter final : public StateSink {
 public:
  explicit BagStateWriter(const std::string& path, const BagStateTopics& topics = {});
  bool ok() const { return bag_.ok(); }
  const std::string& error() const { return bag_.error(); }
  void on_state(const PublishedState& s) override;
  // The truth (sensor frame), written once before close.
  void write_truth(const std::vector<core::TimedPosition>& truth);
  bool close() { return bag_.close(); }
  std::uint64_t states() const { return states_; }

 private:
  recording::BagWriter bag_;
  BagStateTopics t_;
  std::uint32_t pose_conn_, odom_conn_;
  std::uint64_t states_ = 0;
};

}  // namespace uavtrack::pipeline
