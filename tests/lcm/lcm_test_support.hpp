#pragma once
// Receiving one message of a type from an LCM instance in tests.

#include <chrono>
#include <lcm/lcm-cpp.hpp>
#include <optional>
#include <string>
#include <vector>

namespace uavtrack::lcm_test {

template <class Msg>
class Collector {
 public:
  Collector(lcm::LCM& lcm, const std::string& channel) : lcm_(lcm) {
    sub_ = lcm_.subscribe(channel, &Collector::on_message, this);
  }
  ~Collector() { lcm_.unsubscribe(sub_); }
  Collector(const Collector&) = delete;
  Collector& operator=(const Collector&) = delete;

  // Handles messages until `count` have arrived or the timeout passed.
  bool wait_for(std::size_t count, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (messages.size() < count && std::chrono::steady_clock::now() < end) {
      lcm_.handleTimeout(50);
    }
    return messages.size() >= count;
  }

  std::vector<Msg> messages;

 private:
  void on_message(const lcm::ReceiveBuffer*, const std::string&, const Msg* m) {
    messages.push_back(*m);
  }
  lcm::LCM& lcm_;
  lcm::Subscription* sub_ = nullptr;
};

}  // namespace uavtrack::lcm_test
