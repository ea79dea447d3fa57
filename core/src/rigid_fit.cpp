#include "uavtrack/core/rigid_fit.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace uavtrack::core {

std::optional<RigidFit> fit_rigid(std::span<const Eigen::Vector3d> from,
                                  std::span<const Eigen::Vector3d> to) {
  const std::size_t n = std::min(from.size(), to.size());
  if (n < 3) return std::nullopt;
  Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    ma += from[i];
    mb += to[i];
  }
  ma /= static_cast<double>(n);
  mb /= static_cast<double>(n);
  // Cross-covariance of the centred sets; its SVD gives the rotation (Umeyama, Eq. 39-40).
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) sigma += (to[i] - mb) * (from[i] - ma).transpose();
  sigma /= static_cast<double>(n);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) s(2, 2) = -1.0;  // no flip
  RigidFit fit;
  fit.transform.rotation = svd.matrixU() * s * svd.matrixV().transpose();
  fit.transform.translation = mb - fit.transform.rotation * ma;
  const Eigen::Vector3d sv = svd.singularValues();
  fit.degenerate = sv(1) <= 1e-9 * std::max(sv(0), 1e-300);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += (fit.transform.apply(from[i]) - to[i]).squaredNorm();
  fit.rms_residual_m = std::sqrt(sum / static_cast<double>(n));
  return fit;
}

std::optional<RigidTransform> parse_rigid_transform(const std::string& text, std::string& error) {
  std::string t = text;
  for (char& c : t)
    if (c == ',' || c == ';' || c == '[' || c == ']') c = ' ';
  std::istringstream in(t);
  std::vector<double> v;
  double x = 0.0;
  while (in >> x) v.push_back(x);
  if (!in.eof()) {
    error = "'" + text + "' is not a list of numbers";
    return std::nullopt;
  }
  for (double d : v)
    if (!std::isfinite(d)) {
      error = "'" + text + "' holds a number that is not finite";
      return std::nullopt;
    }
  RigidTransform r;
  if (v.size() == 7) {
    Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      error =
          "the quaternion (qx, qy, qz, qw) has norm " + std::to_string(q.norm()) + " (expected 1)";
      return std::nullopt;
    }
    r.rotation = q.normalized().toRotationMatrix();
    r.translation = {v[0], v[1], v[2]};
    return r;
  }
  if (v.size() == 16) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = v[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d rot = m.topLeftCorner<3, 3>();
    if ((rot * rot.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-3 ||
        rot.determinant() < 0.0 || m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
      error = "the 4x4 is not a rigid transform (a rotation, a translation, last row 0 0 0 1)";
      return std::nullopt;
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(rot, Eigen::ComputeFullU | Eigen::ComputeFullV);
    r.rotation = svd.matrixU() * svd.matrixV().transpose();  // the nearest rotation
    r.translation = m.topRightCorner<3, 1>();
    return r;
  }
  error = "expected 7 numbers (x,y,z,qx,qy,qz,qw) or 16 (a row-major 4x4), found " +
          std::to_string(v.size());
  return std::nullopt;
}

std::string describe(const RigidTransform& t) {
  const Eigen::Quaterniond q(t.rotation);
  const double r2d = 180.0 / 3.14159265358979323846;
  const Eigen::Matrix3d& m = t.rotation;
  // Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll).
  const double pitch = std::asin(std::clamp(-m(2, 0), -1.0, 1.0));
  const double roll = std::atan2(m(2, 1), m(2, 2));
  const double yaw = std::atan2(m(1, 0), m(0, 0));
  char b[256];
  std::snprintf(b, sizeof b,
                "t = (%.3f, %.3f, %.3f) m, q = (%.5f, %.5f, %.5f, %.5f), roll/pitch/yaw = "
                "(%.2f, %.2f, %.2f) deg",
                t.translation.x(), t.translation.y(), t.translation.z(), q.x(), q.y(), q.z(), q.w(),
                roll * r2d, pitch * r2d, yaw * r2d);
  return b;
}

}  // namespace uavtrack::core
