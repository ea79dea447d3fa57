#pragma once
// The sliding window of the most recent scans, each kept once and indexed once. AST and ADT read
// their own lengths from the same window.

#include <cstdint>
#include <vector>

#include "uavtrack/core/scan.hpp"
#include "uavtrack/core/scan_grid.hpp"

namespace uavtrack::core {

struct PointCounters {
  std::uint64_t accepted = 0;
  std::uint64_t non_finite = 0;  // NaN or inf coordinates
  std::uint64_t no_return = 0;   // (0,0,0): the sensor saw nothing
};

// True for a point the tracker can use; counts the reason when it cannot.
bool accept_point(const Point& p, PointCounters& counters);

class ScanWindow {
 public:
  struct Entry {
    TimeNs t_ns = 0;
    ScanGrid grid;
  };

  explicit ScanWindow(int capacity = 50, double cell_size_m = 0.5);

  // Adds a scan as the newest, dropping the oldest when full; invalid points are counted, not kept.
  void push(const ScanView& scan);
  void clear();

  int capacity() const { return static_cast<int>(entries_.size()); }
  int size() const { return size_; }
  // age 0 is the newest scan; age < size().
  const Entry& at_age(int age) const;
  const PointCounters& counters() const { return counters_; }

 private:
  std::vector<Entry> entries_;
  std::vector<Point> staging_;
  int newest_ = -1;
  int size_ = 0;
  PointCounters counters_;
};

}  // namespace uavtrack::core
