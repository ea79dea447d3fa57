#pragma once
// Publishing the state (every scan, on the tracker thread) and the status (1 Hz) over LCM.

#include <atomic>
#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <uavtrack/track_state_t.hpp>
#include <uavtrack/tracker_status_t.hpp>
#include <vector>

#include "state_sink.hpp"
#include "status_message.hpp"

namespace uavtrack::lcm_io {

// A state sink that publishes each state as track_state_t. The message and its encode buffer
// are kept, so a state costs no allocation of ours. `lcm` must outlive the publisher; LCM allows
// publishing from this thread while another thread handles incoming messages.
class LcmStatePublisher final : public pipeline::StateSink {
 public:
  LcmStatePublisher(lcm::LCM& lcm, std::string channel);
  void on_state(const pipeline::PublishedState& s) override;

  const std::string& channel() const { return channel_; }
  std::uint64_t published() const { return published_.load(std::memory_order_relaxed); }
  std::uint64_t failures() const { return failures_.load(std::memory_order_relaxed); }

 private:
  lcm::LCM& lcm_;
  std::string channel_;
  uavtrack::track_state_t message_{};
  std::vector<std::uint8_t> buffer_;
  std::atomic<std::uint64_t> published_{0};
  std::atomic<std::uint64_t> failures_{0};
};

// Publishes tracker_status_t reports, numbering them.
class LcmStatusPublisher {
 public:
  LcmStatusPublisher(lcm::LCM& lcm, std::string channel);
  // False when LCM refused the message.
  bool publish(const StatusSnapshot& s);
  std::int64_t published() const { return sequence_; }

 private:
  lcm::LCM& lcm_;
  std::string channel_;
  std::int64_t sequence_ = 0;
};

}  // namespace uavtrack::lcm_io
