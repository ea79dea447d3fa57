#include "lcm_publishers.hpp"

#include <utility>

#include "state_message.hpp"

namespace uavtrack::lcm_io {

LcmStatePublisher::LcmStatePublisher(lcm::LCM& lcm, std::string channel)
    : lcm_(lcm), channel_(std::move(channel)) {
  // Every field is fixed size: one buffer fits every state.
  buffer_.resize(static_cast<std::size_t>(message_.getEncodedSize()));
}

void LcmStatePublisher::on_state(const pipeline::PublishedState& s) {
  fill_state_message(s, message_);
  const int size = message_.getEncodedSize();
  if (static_cast<std::size_t>(size) > buffer_.size())
    buffer_.resize(static_cast<std::size_t>(size));
  const int n = message_.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
  if (n < 0 || lcm_.publish(channel_, buffer_.data(), static_cast<unsigned int>(n)) != 0) {
    failures_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  published_.fetch_add(1, std::memory_order_relaxed);
}

LcmStatusPublisher::LcmStatusPublisher(lcm::LCM& lcm, std::string channel)
    : lcm_(lcm), channel_(std::move(channel)) {}

bool LcmStatusPublisher::publish(const StatusSnapshot& s) {
  const uavtrack::tracker_status_t m = make_status_message(s, sequence_);
  if (lcm_.publish(channel_, &m) != 0) return false;
  ++sequence_;
  return true;
}

}  // namespace uavtrack::lcm_io
