#include "uavtrack/detect/background_model.hpp"

#include <cmath>

#include "voxel_key.hpp"

namespace uavtrack::detect {

using voxel_key::pack;
using voxel_key::unpack;

core::ConfigErrors validate(const BackgroundConfig& c) {
  core::ConfigErrors e;
  core::check_range(e, "voxel_m", c.voxel_m, 0.05, 5.0);
  core::check_range(e, "learn_images", c.learn_images, 1, 100000);
  core::check_range(e, "min_learn_images", c.min_learn_images, 1, 100000);
  core::check_range(e, "static_fraction", c.static_fraction, 0.01, 1.0);
  core::check_range(e, "ground_cell_m", c.ground_cell_m, 0.1, 20.0);
  core::check_range(e, "ground_search_m", c.ground_search_m, 0.0, 50.0);
  return e;
}

BackgroundModel::BackgroundModel(const BackgroundConfig& config) : c_(config) {}

std::uint64_t BackgroundModel::key(const Eigen::Vector3f& p) const {
  const double inv = 1.0 / c_.voxel_m;
  return pack(static_cast<std::int64_t>(std::floor(p.x() * inv)),
              static_cast<std::int64_t>(std::floor(p.y() * inv)),
              static_cast<std::int64_t>(std::floor(p.z() * inv)));
}

void BackgroundModel::learn(std::span<const core::Point> points) {
  if (frozen()) return;
  for (const core::Point& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (p.x == 0.0F && p.y == 0.0F && p.z == 0.0F) continue;
    Voxel& v = voxels_[key(Eigen::Vector3f(p.x, p.y, p.z))];
    if (v.last_image != images_) {
      v.last_image = images_;
      ++v.images;
      v.min_z = p.z;
    } else if (p.z < v.min_z) {
      v.min_z = p.z;
    }
  }
  ++images_;
  ground_valid_ = false;
}

bool BackgroundModel::is_static(std::uint64_t k) const {
  const auto it = voxels_.find(k);
  return it != voxels_.end() &&
         it->second.images >= std::max(1.0, c_.static_fraction * static_cast<double>(images_));
}

template <typename Pred>
bool BackgroundModel::in_or_next_to(const Eigen::Vector3f& p, Pred voxel_holds) const {
  const std::uint64_t k = key(p);
  if (voxel_holds(k)) return true;  // the common case: one look-up
  const std::int64_t x = unpack(k, 42), y = unpack(k, 21), z = unpack(k, 0);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        if ((dx | dy | dz) != 0 && voxel_holds(pack(x + dx, y + dy, z + dz))) return true;
  return false;
}

bool BackgroundModel::is_background(const Eigen::Vector3f& p) const {
  return in_or_next_to(p, [this](std::uint64_t k) { return is_static(k); });
}

bool BackgroundModel::seen_while_learning(const Eigen::Vector3f& p, int min_images) const {
  return in_or_next_to(p, [&](std::uint64_t k) {
    const auto it = voxels_.find(k);
    return it != voxels_.end() && it->second.images >= min_images;
  });
}

void BackgroundModel::rebuild_ground() const {
  ground_.clear();
  const double inv = 1.0 / c_.ground_cell_m;
  for (const auto& [k, v] : voxels_) {
    if (!is_static(k)) continue;
    const double cx = (static_cast<double>(unpack(k, 42)) + 0.5) * c_.voxel_m;
    const double cy = (static_cast<double>(unpack(k, 21)) + 0.5) * c_.voxel_m;
    const std::uint64_t g = pack(static_cast<std::int64_t>(std::floor(cx * inv)),
                                 static_cast<std::int64_t>(std::floor(cy * inv)), 0);
    const auto it = ground_.find(g);
    if (it == ground_.end() || v.min_z < it->second) ground_[g] = v.min_z;
  }
  ground_valid_ = true;
}

bool BackgroundModel::ground_below(double x, double y, double& z) const {
  if (!ground_valid_) rebuild_ground();
  const double inv = 1.0 / c_.ground_cell_m;
  const auto cx = static_cast<std::int64_t>(std::floor(x * inv));
  const auto cy = static_cast<std::int64_t>(std::floor(y * inv));
  const auto r = static_cast<std::int64_t>(std::ceil(c_.ground_search_m * inv));
  bool found = false;
  for (std::int64_t i = -r; i <= r; ++i)
    for (std::int64_t j = -r; j <= r; ++j) {
      const auto it = ground_.find(pack(cx + i, cy + j, 0));
      if (it == ground_.end()) continue;
      if (!found || it->second < z) z = it->second;
      found = true;
    }
  return found;
}

}  // namespace uavtrack::detect
