#include "log_throttle.hpp"

namespace uavtrack::config {

bool LogThrottle::allow(std::int64_t now_ns, std::uint64_t& left_out) {
  if (logged_ && now_ns - last_ns_ < period_ns_) {
    ++left_out_;
    return false;
  }
  logged_ = true;
  last_ns_ = now_ns;
  left_out = left_out_;
  left_out_ = 0;
  return true;
}

}  // namespace uavtrack::config
