#include "uavtrack/core/scan_window.hpp"

#include <cstddef>

namespace uavtrack::core {

ScanWindow::ScanWindow(int capacity, double cell_size_m, bool index_on_push)
    : index_on_push_(index_on_push),
      entries_(static_cast<std::size_t>(capacity < 1 ? 1 : capacity), Entry(cell_size_m)) {}

const ScanGrid& ScanWindow::Entry::grid() const {
  if (!indexed_) {
    grid_.build(points_);
    indexed_ = true;
  }
  return grid_;
}

void ScanWindow::push(const ScanView& scan, const IndexRegion* region) {
  const std::size_t total = scan.points.size();
  if (staging_.size() < total) staging_.resize(total + total / 2);
  std::size_t kept = 0;
  if (region == nullptr) {
    for (const Point& p : scan.points) {
      if (accept_point(p, counters_)) staging_[kept++] = p;
    }
  } else {
    // Branch-free: points in time order fall in and out of the region at random. Float arithmetic
    // is exact enough for a region of metres; the distance test is false for NaN and inf.
    const float cx = static_cast<float>(region->centre.x());
    const float cy = static_cast<float>(region->centre.y());
    const float cz = static_cast<float>(region->centre.z());
    const float r2 = static_cast<float>(region->radius_m * region->radius_m);
    std::uint64_t non_finite = 0, no_return = 0;
    for (const Point& p : scan.points) {
      const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
      const bool zero = p.x == 0.0F && p.y == 0.0F && p.z == 0.0F;
      const float dx = p.x - cx, dy = p.y - cy, dz = p.z - cz;
      const bool inside = dx * dx + dy * dy + dz * dz <= r2;
      staging_[kept] = p;
      kept += static_cast<std::size_t>(inside && !zero);
      non_finite += static_cast<std::uint64_t>(!finite);
      no_return += static_cast<std::uint64_t>(zero);
    }
    counters_.non_finite += non_finite;
    counters_.no_return += no_return;
    counters_.outside_region += total - kept - non_finite - no_return;
    if (region->scene != nullptr && region->scene->ready()) kept = drop_static(kept, *region);
  }
  counters_.accepted += kept;
  newest_ = (newest_ + 1) % capacity();
  Entry& e = entries_[static_cast<std::size_t>(newest_)];
  e.t_ns = scan.t_ns;
  if (index_on_push_) {
    e.grid_.build(std::span<const Point>(staging_.data(), kept));
    e.indexed_ = true;
  } else {
    // Copied (not swapped with staging_): an entry's buffer then holds what the scan kept, few
    // points while a track runs, where staging_ must hold a whole scan.
    e.points_.assign(staging_.begin(), staging_.begin() + static_cast<std::ptrdiff_t>(kept));
    e.indexed_ = false;
  }
  if (size_ < capacity()) ++size_;
}

void ScanWindow::clear() {
  size_ = 0;
  newest_ = -1;
}

std::size_t ScanWindow::drop_static(std::size_t kept, const IndexRegion& region) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < kept; ++i) {
    const Point& p = staging_[i];
    const bool fixed = p.z < region.below_z || region.scene->is_static({p.x, p.y, p.z});
    staging_[out] = p;
    out += fixed ? 0 : 1;
  }
  counters_.static_scene += kept - out;
  return out;
}

const ScanWindow::Entry& ScanWindow::at_age(int age) const {
  const int n = capacity();
  return entries_[static_cast<std::size_t>(((newest_ - age) % n + n) % n)];
}

}  // namespace uavtrack::core
