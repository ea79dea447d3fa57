#include "read_pacer.hpp"

#include <algorithm>
#include <cstdlib>

namespace uavtrack::live {

void ReadPacer::restart(std::int64_t received_ns, std::int64_t t_ns) {
  steady_ = false;
  window_received_ = received_ns;
  window_t_ = t_ns;
  lag_now_ = lag_before_ = received_ns - t_ns;
}

void ReadPacer::observe(std::int64_t received_ns, std::int64_t newest_t_ns) {
  if (newest_t_ns <= 0) return;  // no point yet
  // No new point (an IMU packet, a rejected one), or a late packet's older one.
  const bool new_clock = have_point_ && newest_t_ns < newest_t_ - kNewClock;
  if (have_point_ && newest_t_ns <= newest_t_ && !new_clock) return;
  if (!have_point_ || new_clock || received_ns < window_received_) {
    restart(received_ns, newest_t_ns);  // the first point, a new sensor clock, a host step back
  } else if (received_ns - window_received_ >= std::chrono::nanoseconds(kWindow).count()) {
    const std::int64_t receipt = received_ns - window_received_;
    const std::int64_t sensor = newest_t_ns - window_t_;
    steady_ = std::llabs(receipt - sensor) * 100 <= receipt;  // the same rate, to 1 %
    window_received_ = received_ns;
    window_t_ = newest_t_ns;
    lag_before_ = lag_now_;
    lag_now_ = received_ns - newest_t_ns;
  }
  have_point_ = true;
  newest_t_ = newest_t_ns;
  lag_now_ = std::min(lag_now_, received_ns - newest_t_ns);
}

std::chrono::nanoseconds ReadPacer::quiet(std::int64_t now_ns) const {
  if (!have_point_ || !steady_) return std::chrono::nanoseconds{0};
  const std::int64_t scan_end = (newest_t_ / period_ns_ + 1) * period_ns_;
  const std::int64_t due = scan_end + std::min(lag_now_, lag_before_);
  const std::int64_t left = due - now_ns - std::chrono::nanoseconds(kMargin).count();
  return std::chrono::nanoseconds{std::max<std::int64_t>(0, left)};
}

}  // namespace uavtrack::live
