#pragma once
// Spatial index of one scan: its points bucketed into a hashed voxel grid, built once when the scan
// enters the window. A radius query visits only the cells that overlap the sphere, so querying the
// last n scans costs n small lookups instead of a KD-tree over the integrated cloud.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "uavtrack/core/point.hpp"

namespace uavtrack::core {

class ScanGrid {
 public:
  explicit ScanGrid(double cell_size_m = 0.5);

  // Re-indexes the grid over points (copied). Allocates only when a scan is larger than any before.
  void build(std::span<const Point> points);

  // Calls visit(const Point&) for every point within radius_m of center.
  template <typename Visit>
  void for_each_within(const Eigen::Vector3d& center, double radius_m, Visit&& visit) const;

  std::size_t size() const { return points_.size(); }
  std::span<const Point> points() const { return points_; }
  double cell_size() const { return cell_; }

 private:
  struct Cell {
    std::uint64_t key = 0;
    std::uint32_t generation = 0;  // a cell is in use only when this equals generation_
    std::uint32_t begin = 0;
    std::uint32_t count = 0;
  };

  static std::uint64_t pack(std::int64_t ix, std::int64_t iy, std::int64_t iz);
  std::int64_t index_of(double v) const {
    return static_cast<std::int64_t>(std::floor(v * inv_cell_));
  }
  const Cell* find(std::uint64_t key) const;
  Cell& find_or_insert(std::uint64_t key);

  double cell_;
  double inv_cell_;
  std::uint32_t generation_ = 0;
  std::vector<Cell> table_;  // open addressing; only the first mask_ + 1 cells are in use
  std::size_t mask_ = 0;     // sized to the scan, so a small scan touches little memory
  std::vector<std::uint32_t> slot_of_;  // per input point: its cell's slot in table_
  std::vector<std::uint32_t> used_slots_;
  std::vector<Point> points_;  // sorted by cell
};

template <typename Visit>
void ScanGrid::for_each_within(const Eigen::Vector3d& center, double radius_m,
                               Visit&& visit) const {
  // A diverged centre (or radius) beyond any sensor's range finds nothing and must not overflow.
  constexpr double kMaxAbs = 1e6;
  if (points_.empty() || !(radius_m >= 0.0 && radius_m < kMaxAbs) || !center.allFinite() ||
      center.cwiseAbs().maxCoeff() > kMaxAbs)
    return;
  const double r2 = radius_m * radius_m;
  const std::int64_t x0 = index_of(center.x() - radius_m), x1 = index_of(center.x() + radius_m);
  const std::int64_t y0 = index_of(center.y() - radius_m), y1 = index_of(center.y() + radius_m);
  const std::int64_t z0 = index_of(center.z() - radius_m), z1 = index_of(center.z() + radius_m);
  // A sphere spanning more cells than the scan has points: visit the points instead.
  const double cells = static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1) *
                       static_cast<double>(z1 - z0 + 1);
  if (cells > static_cast<double>(points_.size())) {
    for (const Point& p : points_) {
      const double dx = p.x - center.x(), dy = p.y - center.y(), dz = p.z - center.z();
      if (dx * dx + dy * dy + dz * dz <= r2) visit(p);
    }
    return;
  }
  for (std::int64_t ix = x0; ix <= x1; ++ix) {
    for (std::int64_t iy = y0; iy <= y1; ++iy) {
      for (std::int64_t iz = z0; iz <= z1; ++iz) {
        const Cell* cell = find(pack(ix, iy, iz));
        if (cell == nullptr) continue;
        for (std::uint32_t i = cell->begin; i < cell->begin + cell->count; ++i) {
          const Point& p = points_[i];
          const double dx = p.x - center.x(), dy = p.y - center.y(), dz = p.z - center.z();
          if (dx * dx + dy * dy + dz * dz <= r2) visit(p);
        }
      }
    }
  }
}

}  // namespace uavtrack::core
