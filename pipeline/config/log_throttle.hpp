#pragma once
// At most one log line per period for an event that anyone on the network can repeat at will (a
// refused command, a stranger's datagram): the occurrences left out are counted and told with the
// next line. Sans-IO: the caller gives the time.

#include <cstdint>

namespace uavtrack::config {

class LogThrottle {
 public:
  explicit LogThrottle(std::int64_t period_ns = 1'000'000'000) : period_ns_(period_ns) {}

  // True when this occurrence is to be logged (now_ns: monotonic); then `left_out` is the number
  // of occurrences not logged since the previous line.
  bool allow(std::int64_t now_ns, std::uint64_t& left_out);

 private:
  std::int64_t period_ns_;
  bool logged_ = false;
  std::int64_t last_ns_ = 0;
  std::uint64_t left_out_ = 0;
};

}  // namespace uavtrack::config
