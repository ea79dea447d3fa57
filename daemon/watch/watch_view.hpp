#pragma once
// What `uavtrack watch` prints: one line per period summing up the track_state_t and
// tracker_status_t messages received in it. Pure: the caller receives, decodes and keeps time.

#include <cstdint>
#include <optional>
#include <string>
#include <uavtrack/track_state_t.hpp>
#include <uavtrack/tracker_status_t.hpp>

namespace uavtrack::watch {

class WatchView {
 public:
  void on_state(const uavtrack::track_state_t& s);
  void on_status(const uavtrack::tracker_status_t& s);
  void on_undecodable() { ++undecodable_; }

  // The line of the period that ends elapsed_s after the watch began and lasted period_s; the next
  // period starts empty (the last status seen is kept: it comes once a second or slower).
  std::string take_line(double elapsed_s, double period_s);

  std::uint64_t states_total() const { return states_total_; }
  std::uint64_t statuses_total() const { return statuses_total_; }

 private:
  std::optional<uavtrack::track_state_t> last_state_;
  std::optional<uavtrack::tracker_status_t> last_status_;
  bool status_new_ = false;
  std::uint64_t states_ = 0;
  std::uint64_t tracking_ = 0;  // states of the period with a measurement
  std::int64_t max_latency_ns_ = -1;
  std::uint64_t undecodable_ = 0;
  std::uint64_t states_total_ = 0;
  std::uint64_t statuses_total_ = 0;
};

// track_state_t.STATUS_* and tracker_status_t.DEVICE_* as words.
const char* track_status_name(std::int8_t status);
const char* device_state_name(std::int8_t state);

}  // namespace uavtrack::watch
