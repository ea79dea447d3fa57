#pragma once
// The sliding window of the most recent scans, each kept once and indexed once. AST and ADT read
// their own lengths from the same window.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "uavtrack/core/scan.hpp"
#include "uavtrack/core/scan_grid.hpp"
#include "uavtrack/core/static_scene.hpp"

namespace uavtrack::core {

struct PointCounters {
  std::uint64_t accepted = 0;        // indexed
  std::uint64_t non_finite = 0;      // NaN or inf coordinates
  std::uint64_t no_return = 0;       // (0,0,0): the sensor saw nothing
  std::uint64_t outside_region = 0;  // valid, but too far from the track to be searched
  std::uint64_t static_scene = 0;    // in the region, but on learnt static structure or the ground
};

// Where points are worth indexing: a sphere around the track, wide enough for the track's motion
// over the window and its search radius. A scan's index then costs its points near the UAV only.
struct IndexRegion {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  // Points of static structure are left out too: in a static voxel of this scene, or lower than
  // below_z (the ground under the track plus a margin).
  const StaticScene* scene = nullptr;
  float below_z = -std::numeric_limits<float>::infinity();
};

// True for a point the tracker can use; counts the reason when it cannot (rejections only).
inline bool accept_point(const Point& p, PointCounters& counters) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
    ++counters.non_finite;
    return false;
  }
  if (p.x == 0.0F && p.y == 0.0F && p.z == 0.0F) {
    ++counters.no_return;
    return false;
  }
  return true;
}

class ScanWindow {
 public:
  class Entry {
   public:
    explicit Entry(double cell_size_m) : grid_(cell_size_m) {}
    TimeNs t_ns = 0;
    // The scan's points indexed (at the first call, unless indexed at its push): while no track
    // runs nothing gathers, and a scan that leaves the window before a track starts is never
    // indexed.
    const ScanGrid& grid() const;

   private:
    friend class ScanWindow;
    mutable ScanGrid grid_;
    mutable bool indexed_ = true;
    std::vector<Point> points_;  // the points to index, until indexed
  };

  // index_on_push: each scan is indexed as it is pushed; otherwise when first read (grid()), so
  // that a scan nothing reads is never indexed (no track: every point of the scan is kept).
  explicit ScanWindow(int capacity = 50, double cell_size_m = 0.5, bool index_on_push = false);

  // Adds a scan as the newest, dropping the oldest when full; invalid points are counted, not kept.
  // With a region, only the points inside it are kept.
  void push(const ScanView& scan, const IndexRegion* region = nullptr);
  void clear();

  int capacity() const { return static_cast<int>(entries_.size()); }
  int size() const { return size_; }
  // age 0 is the newest scan; age < size().
  const Entry& at_age(int age) const;
  const PointCounters& counters() const { return counters_; }

 private:
  std::size_t drop_static(std::size_t kept, const IndexRegion& region);

  bool index_on_push_;
  std::vector<Entry> entries_;
  std::vector<Point> staging_;
  int newest_ = -1;
  int size_ = 0;
  PointCounters counters_;
};

}  // namespace uavtrack::core
