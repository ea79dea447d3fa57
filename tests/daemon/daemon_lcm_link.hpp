#pragma once
// The test's side of the daemon's LCM channels: every state and status received, with the time
// it arrived, and commands sent.

#include <chrono>
#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <uavtrack/track_command_t.hpp>
#include <uavtrack/track_state_t.hpp>
#include <uavtrack/tracker_status_t.hpp>
#include <vector>

namespace uavtrack::daemon_test {

class DaemonLcmLink {
 public:
  using Clock = std::chrono::steady_clock;

  explicit DaemonLcmLink(const std::string& url) : lcm_(url) {
    if (!lcm_.good()) return;
    auto* s = lcm_.subscribe("UAVTRACK_STATE", &DaemonLcmLink::on_state, this);
    auto* t = lcm_.subscribe("UAVTRACK_STATUS", &DaemonLcmLink::on_status, this);
    s->setQueueCapacity(10000);  // the test may be busy for a moment; keep every state
    t->setQueueCapacity(100);
  }
  bool good() { return lcm_.good(); }

  // Handles messages until done() or the timeout; returns done().
  template <typename Done>
  bool pump_until(Done&& done, std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    while (!done()) {
      if (Clock::now() > end) return false;
      lcm_.handleTimeout(20);
    }
    return true;
  }
  void pump_for(std::chrono::milliseconds d) {
    pump_until([] { return false; }, d);
  }

  void send(const track_command_t& c) { lcm_.publish("UAVTRACK_CMD", &c); }
  // Any bytes on the command channel, as any host on the multicast group can send them.
  void send_raw(const std::vector<std::uint8_t>& bytes) {
    lcm_.publish("UAVTRACK_CMD", bytes.data(), static_cast<unsigned>(bytes.size()));
  }

  std::vector<track_state_t> states;
  std::vector<Clock::time_point> state_arrivals;
  std::vector<tracker_status_t> statuses;

 private:
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const track_state_t* m) {
    states.push_back(*m);
    state_arrivals.push_back(Clock::now());
  }
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const tracker_status_t* m) {
    statuses.push_back(*m);
  }

  lcm::LCM lcm_;
};

}  // namespace uavtrack::daemon_test
