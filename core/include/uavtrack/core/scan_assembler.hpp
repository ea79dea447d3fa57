#pragma once
// Cuts the point stream into scans by sensor time: scan k holds the points stamped in
// [k P, (k+1) P) and is stamped (k+1) P, the end of its period. Live and replay share it, so the
// same packets give the same scans whatever their arrival timing.

#include <cstdint>
#include <span>
#include <vector>

#include "uavtrack/core/config_error.hpp"
#include "uavtrack/core/scan.hpp"

namespace uavtrack::core {

struct ScanAssemblerConfig {
  TimeNs period_ns = 10'000'000;  // 100 Hz
  int max_gap_scans = 100;  // a silence up to this long is filled with empty scans; longer: a jump
};
ConfigErrors validate(const ScanAssemblerConfig& c);

struct ScanAssemblerCounters {
  std::uint64_t scans = 0;        // emitted, empty ones included
  std::uint64_t empty_scans = 0;  // emitted to fill a silence
  std::uint64_t late_points = 0;  // older than the open scan, or beyond +-2^62 ns: dropped
  std::uint64_t jumps = 0;        // the clock moved back, or forward by more than max_gap_scans
};

class ScanAssembler {
 public:
  explicit ScanAssembler(const ScanAssemblerConfig& config = {});

  // Adds points in arrival order; emit(const ScanView&) is called for every scan completed.
  template <typename Emit>
  void add(std::span<const Point> points, Emit&& emit);
  // Emits the open scan, if it holds points (end of a stream).
  template <typename Emit>
  void flush(Emit&& emit);

  const ScanAssemblerCounters& counters() const { return counters_; }

 private:
  TimeNs period_start(TimeNs t) const;
  template <typename Emit>
  void close_until(TimeNs t, Emit&& emit);

  ScanAssemblerConfig c_;
  std::vector<Point> open_;
  bool has_open_ = false;
  TimeNs open_start_ = 0;
  ScanAssemblerCounters counters_;
};

template <typename Emit>
void ScanAssembler::close_until(TimeNs t, Emit&& emit) {
  const TimeNs start = period_start(t);
  const TimeNs gap = (start - open_start_) / c_.period_ns - 1;  // whole empty periods between
  emit(ScanView{open_start_ + c_.period_ns, open_});
  ++counters_.scans;
  open_.clear();
  if (start < open_start_ || gap > c_.max_gap_scans) {
    ++counters_.jumps;
  } else {
    for (TimeNs k = 1; k <= gap; ++k) {
      emit(ScanView{open_start_ + (k + 1) * c_.period_ns, {}});
      ++counters_.scans;
      ++counters_.empty_scans;
    }
  }
  open_start_ = start;
}

template <typename Emit>
void ScanAssembler::add(std::span<const Point> points, Emit&& emit) {
  constexpr TimeNs kMaxTime = TimeNs{1} << 62;  // 146 years: room for the arithmetic below
  std::size_t i = 0;
  while (i < points.size()) {
    const Point& p = points[i];
    if (p.t_ns > kMaxTime || p.t_ns < -kMaxTime) {
      ++counters_.late_points;
      ++i;
      continue;
    }
    if (!has_open_) {
      has_open_ = true;
      open_start_ = period_start(p.t_ns);
    }
    const TimeNs end = open_start_ + c_.period_ns;
    if (p.t_ns >= open_start_ && p.t_ns < end) {
      // The common case: a run of points inside the open scan, appended at once.
      std::size_t j = i + 1;
      while (j < points.size() && points[j].t_ns >= open_start_ && points[j].t_ns < end) ++j;
      open_.insert(open_.end(), points.begin() + static_cast<std::ptrdiff_t>(i),
                   points.begin() + static_cast<std::ptrdiff_t>(j));
      i = j;
      continue;
    }
    if (p.t_ns >= end) {
      close_until(p.t_ns, emit);
    } else if (open_start_ - p.t_ns > c_.max_gap_scans * c_.period_ns) {
      // The sensor clock was reset (device reboot, new time source): start again from here.
      close_until(p.t_ns, emit);
    } else {
      ++counters_.late_points;
      ++i;
    }
  }
}

template <typename Emit>
void ScanAssembler::flush(Emit&& emit) {
  if (has_open_ && !open_.empty()) {
    emit(ScanView{open_start_ + c_.period_ns, open_});
    ++counters_.scans;
  }
  open_.clear();
  has_open_ = false;
}

}  // namespace uavtrack::core
