#include "uavtrack/recording/ros_message_encoding.hpp"

#include <algorithm>
#include <array>
#include <bit>

namespace uavtrack::recording {

namespace {

const std::string kSep = std::string(80, '=') + "\n";
const std::string kHeader = "MSG: std_msgs/Header\nuint32 seq\ntime stamp\nstring frame_id\n";
const std::string kPose = "MSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n";
const std::string kPoint = "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n";
const std::string kQuaternion =
    "MSG: geometry_msgs/Quaternion\nfloat64 x\nfloat64 y\nfloat64 z\nfloat64 w\n";
const std::string kPoseCov =
    "MSG: geometry_msgs/PoseWithCovariance\nPose pose\nfloat64[36] covariance\n";
const std::string kTwistCov =
    "MSG: geometry_msgs/TwistWithCovariance\nTwist twist\nfloat64[36] covariance\n";
const std::string kTwist = "MSG: geometry_msgs/Twist\nVector3 linear\nVector3 angular\n";
const std::string kVector3 = "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n";

class Out {
 public:
  template <class T>
  void put(T v) {
    const auto raw = std::bit_cast<std::array<std::uint8_t, sizeof(T)>>(v);
    if constexpr (std::endian::native == std::endian::little)
      b.insert(b.end(), raw.begin(), raw.end());
    else
      b.insert(b.end(), raw.rbegin(), raw.rend());
  }
  void str(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  void time(std::int64_t ns) {
    put(static_cast<std::uint32_t>(ns / 1'000'000'000));
    put(static_cast<std::uint32_t>(ns % 1'000'000'000));
  }
  void header(const RosHeader& h) {
    put(h.seq);
    time(h.stamp_ns);
    str(h.frame_id);
  }
  void pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
    for (int i = 0; i < 3; ++i) put(p[i]);
    put(q.x());
    put(q.y());
    put(q.z());
    put(q.w());
  }
  void cov(const Covariance6& c) {
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < 6; ++k) put(c(r, k));  // row-major, as ROS stores it
  }
  std::vector<std::uint8_t> b;
};

}  // namespace

BagTopic livox_custom_msg_topic(const std::string& topic) {
  return {topic, "livox_ros_driver/CustomMsg", "e4d6829bdfe657cb6c21a746c86b21a6",
          "Header header\nuint64 timebase\nuint32 point_num\nuint8 lidar_id\nuint8[3] rsvd\n"
          "CustomPoint[] points\n" +
              kSep + kHeader + kSep +
              "MSG: livox_ros_driver/CustomPoint\nuint32 offset_time\nfloat32 x\nfloat32 y\n"
              "float32 z\nuint8 reflectivity\nuint8 tag\nuint8 line\n"};
}

BagTopic pose_with_covariance_stamped_topic(const std::string& topic) {
  return {topic, "geometry_msgs/PoseWithCovarianceStamped", "953b798c0f514ff060a53a3498ce6246",
          "Header header\nPoseWithCovariance pose\n" + kSep + kHeader + kSep + kPoseCov + kSep +
              kPose + kSep + kPoint + kSep + kQuaternion};
}

BagTopic odometry_topic(const std::string& topic) {
  return {topic, "nav_msgs/Odometry", "cd5e73d190d741a2f92e81eda573aca7",
          "Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
          "geometry_msgs/TwistWithCovariance twist\n" +
              kSep + kHeader + kSep + kPoseCov + kSep + kPose + kSep + kPoint + kSep + kQuaternion +
              kSep + kTwistCov + kSep + kTwist + kSep + kVector3};
}

BagTopic pose_stamped_topic(const std::string& topic) {
  return {topic, "geometry_msgs/PoseStamped", "d3812c3cbc69362b77dc0b19b345f8f5",
          "Header header\nPose pose\n" + kSep + kHeader + kSep + kPose + kSep + kPoint + kSep +
              kQuaternion};
}

std::vector<std::uint8_t> encode_custom_msg(const RosHeader& h, std::span<const core::Point> points,
                                            std::uint8_t lidar_id) {
  Out o;
  o.b.reserve(64 + points.size() * 19);
  o.header(h);
  const std::int64_t base = points.empty() ? h.stamp_ns : points.front().t_ns;
  o.put(static_cast<std::uint64_t>(base));
  o.put(static_cast<std::uint32_t>(points.size()));
  o.put(lidar_id);
  for (int i = 0; i < 3; ++i) o.put(std::uint8_t{0});
  o.put(static_cast<std::uint32_t>(points.size()));
  for (const core::Point& p : points) {
    o.put(static_cast<std::uint32_t>(std::max<std::int64_t>(0, p.t_ns - base)));
    o.put(p.x);
    o.put(p.y);
    o.put(p.z);
    o.put(p.reflectivity);
    o.put(p.tag);
    o.put(std::uint8_t{0});  // line: not kept by the tracker's points
  }
  return std::move(o.b);
}

std::vector<std::uint8_t> encode_pose_with_covariance_stamped(const RosHeader& h,
                                                              const Eigen::Vector3d& p,
                                                              const Eigen::Quaterniond& q,
                                                              const Covariance6& pose_cov) {
  Out o;
  o.header(h);
  o.pose(p, q);
  o.cov(pose_cov);
  return std::move(o.b);
}

std::vector<std::uint8_t> encode_odometry(const RosHeader& h, const std::string& child_frame,
                                          const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                          const Covariance6& pose_cov, const Eigen::Vector3d& v,
                                          const Eigen::Vector3d& w, const Covariance6& twist_cov) {
  Out o;
  o.header(h);
  o.str(child_frame);
  o.pose(p, q);
  o.cov(pose_cov);
  for (int i = 0; i < 3; ++i) o.put(v[i]);
  for (int i = 0; i < 3; ++i) o.put(w[i]);
  o.cov(twist_cov);
  return std::move(o.b);
}

std::vector<std::uint8_t> encode_pose_stamped(const RosHeader& h, const Eigen::Vector3d& p,
                                              const Eigen::Quaterniond& q) {
  Out o;
  o.header(h);
  o.pose(p, q);
  return std::move(o.b);
}

}  // namespace uavtrack::recording
