#pragma once
// How long the ingest thread may let the device's datagrams wait in the socket: until shortly
// before the one that closes the current scan is due. Only that datagram's delay reaches a state;
// the others wait at no cost to any state, and a read of a dozen costs one wake-up instead of a
// dozen. Sans-IO: receipt times and sensor times in, a duration out.
//
// A datagram is due at its sensor time plus the smallest lag (receipt minus sensor time) of the
// recent datagrams: one that came late says nothing about when the next will come. Pauses only
// while the device's clock runs at the host's rate (to 1 %): a capture sent faster than real
// time, or a device clock that jumps, is read as it comes.

#include <chrono>
#include <cstdint>

namespace uavtrack::live {

class ReadPacer {
 public:
  // Reads resume this long before the closing datagram is due: the host's wake-up latency and
  // what the lag of the recent datagrams does not show.
  static constexpr std::chrono::microseconds kMargin{1500};
  // The lag is the least over the last one to two windows; the rate is measured over one.
  static constexpr std::chrono::milliseconds kWindow{100};
  // A point this much older than the newest is a new sensor clock (a late packet is at most a
  // scan older).
  static constexpr std::int64_t kNewClock = 1'000'000'000;

  explicit ReadPacer(std::int64_t scan_period_ns) : period_ns_(scan_period_ns) {}

  // A datagram received at received_ns (the receipt clock) after which the newest point queued
  // has sensor time newest_t_ns (0: none yet).
  void observe(std::int64_t received_ns, std::int64_t newest_t_ns);
  // How long reads may pause at now_ns (the receipt clock); zero: read as datagrams come.
  std::chrono::nanoseconds quiet(std::int64_t now_ns) const;

 private:
  void restart(std::int64_t received_ns, std::int64_t t_ns);

  std::int64_t period_ns_;
  bool have_point_ = false;
  bool steady_ = false;               // the last window's rate was the host's
  std::int64_t newest_t_ = 0;         // newest point's sensor time
  std::int64_t window_received_ = 0;  // the current window's first receipt ...
  std::int64_t window_t_ = 0;         // ... and its sensor time
  std::int64_t lag_now_ = 0;          // least lag in the current window
  std::int64_t lag_before_ = 0;       // ... and in the one before
};

}  // namespace uavtrack::live
