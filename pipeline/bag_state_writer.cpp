#include "bag_state_writer.hpp"

#include <cmath>

#include "uavtrack/recording/ros_message_encoding.hpp"

namespace uavtrack::pipeline {

namespace {
// ROS marks a covariance entry it does not know with a large variance; the tracker estimates no
// roll, pitch or (with the KF) yaw.
constexpr double kUnknownVariance = 1e6;
}  // namespace

BagStateWriter::BagStateWriter(const std::string& path, const BagStateTopics& topics)
    : bag_(path), t_(topics) {
  pose_conn_ = bag_.add_topic(recording::pose_with_covariance_stamped_topic(t_.pose));
  odom_conn_ = bag_.add_topic(recording::odometry_topic(t_.odometry));
}

void BagStateWriter::on_state(const PublishedState& p) {
  const core::TrackState& s = p.state;
  if (!s.has_estimate || !bag_.ok()) return;
  const recording::RosHeader h{static_cast<std::uint32_t>(p.sequence), s.t_ns, t_.frame_id};
  const double yaw = s.has_heading ? s.heading_rad : 0.0;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  recording::Covariance6 pose = recording::Covariance6::Zero();
  pose.topLeftCorner<3, 3>() = s.covariance.topLeftCorner<3, 3>();
  pose(3, 3) = pose(4, 4) = pose(5, 5) = kUnknownVariance;
  recording::Covariance6 twist = recording::Covariance6::Zero();
  twist.topLeftCorner<3, 3>() = s.covariance.bottomRightCorner<3, 3>();
  twist(3, 3) = twist(4, 4) = twist(5, 5) = kUnknownVariance;
  const Eigen::Vector3d w(0.0, 0.0, s.has_heading ? s.turn_rate_radps : 0.0);
  bag_.write(pose_conn_, s.t_ns,
             recording::encode_pose_with_covariance_stamped(h, s.position, q, pose));
  bag_.write(odom_conn_, s.t_ns,
             recording::encode_odometry(h, "uav", s.position, q, pose, s.velocity, w, twist));
  ++states_;
}

void BagStateWriter::write_truth(const std::vector<core::TimedPosition>& truth) {
  const std::uint32_t conn = bag_.add_topic(recording::pose_stamped_topic(t_.truth));
  std::uint32_t seq = 0;
  for (const core::TimedPosition& p : truth)
    bag_.write(conn, p.t_ns,
               recording::encode_pose_stamped({seq++, p.t_ns, t_.frame_id}, p.p,
                                              Eigen::Quaterniond::Identity()));
}

}  // namespace uavtrack::pipeline
