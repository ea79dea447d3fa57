#pragma once
// The rigid transform (rotation and translation, no scale) that best maps one point set onto
// another in the least-squares sense: Umeyama (1991) with the scale fixed at 1, the closed form
// Horn (1987) also gives. Used to bring a motion-capture trajectory (world frame) into the
// sensor frame when no world-to-sensor transform is known.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>

namespace uavtrack::core {

struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
};

struct RigidFit {
  RigidTransform transform;
  double rms_residual_m = 0.0;
  // The points lie on a line (or a point): the rotation about that line is not determined.
  bool degenerate = false;
};

// T minimising sum |T from_i - to_i|^2 over pairs; nothing for fewer than 3 pairs.
std::optional<RigidFit> fit_rigid(std::span<const Eigen::Vector3d> from,
                                  std::span<const Eigen::Vector3d> to);

// "x y z qx qy qz qw" or the 16 numbers of a row-major 4x4 (last row 0 0 0 1), separated by
// commas or spaces; error says what was expected.
std::optional<RigidTransform> parse_rigid_transform(const std::string& text, std::string& error);
// "t = (x, y, z) m, q = (qx, qy, qz, qw), roll/pitch/yaw = (r, p, y) deg".
std::string describe(const RigidTransform& t);

}  // namespace uavtrack::core
