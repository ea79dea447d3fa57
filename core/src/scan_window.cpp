#include "uavtrack/core/scan_window.hpp"

#include <cmath>

namespace uavtrack::core {

bool accept_point(const Point& p, PointCounters& counters) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
    ++counters.non_finite;
    return false;
  }
  if (p.x == 0.0F && p.y == 0.0F && p.z == 0.0F) {
    ++counters.no_return;
    return false;
  }
  ++counters.accepted;
  return true;
}

ScanWindow::ScanWindow(int capacity, double cell_size_m)
    : entries_(static_cast<std::size_t>(capacity < 1 ? 1 : capacity),
               Entry{0, ScanGrid(cell_size_m)}) {}

void ScanWindow::push(const ScanView& scan) {
  staging_.clear();
  for (const Point& p : scan.points) {
    if (accept_point(p, counters_)) staging_.push_back(p);
  }
  newest_ = (newest_ + 1) % capacity();
  Entry& e = entries_[static_cast<std::size_t>(newest_)];
  e.t_ns = scan.t_ns;
  e.grid.build(staging_);
  if (size_ < capacity()) ++size_;
}

void ScanWindow::clear() {
  size_ = 0;
  newest_ = -1;
}

const ScanWindow::Entry& ScanWindow::at_age(int age) const {
  const int n = capacity();
  return entries_[static_cast<std::size_t>(((newest_ - age) % n + n) % n)];
}

}  // namespace uavtrack::core
