#include "uavtrack/driver/emulator/fault_injector.hpp"

#include <algorithm>
#include <cstring>

namespace uavtrack::driver::emulator {

FaultInjector::FaultInjector(std::uint64_t seed, FaultConfig config)
    : config_(config), rng_(seed) {}

bool FaultInjector::chance(double p) {
  if (p <= 0.0) return false;
  if (p >= 1.0) return true;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

void FaultInjector::send(DatagramSink& sink, const Endpoint& to,
                         std::span<const std::uint8_t> datagram) {
  if (datagram.empty() || datagram.size() > scratch_.size()) return;
  if (chance(config_.loss)) {
    ++stats_.dropped;
    return;
  }
  std::span<const std::uint8_t> bytes = datagram;
  if (chance(config_.corrupt)) {
    std::memcpy(scratch_.data(), datagram.data(), datagram.size());
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, datagram.size() - 1)(rng_);
    const auto flip = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(1, 255)(rng_));
    scratch_[at] = static_cast<std::uint8_t>(scratch_[at] ^ flip);
    bytes = std::span<const std::uint8_t>(scratch_.data(), datagram.size());
    ++stats_.corrupted;
  }
  if (held_size_ == 0 && chance(config_.reorder)) {
    std::memcpy(held_.data(), bytes.data(), bytes.size());
    held_size_ = bytes.size();
    held_to_ = to;
    ++stats_.reordered;
    return;
  }
  sink.send(to, bytes);
  if (chance(config_.duplicate)) {
    sink.send(to, bytes);
    ++stats_.duplicated;
  }
  if (held_size_ > 0) {
    sink.send(held_to_, std::span<const std::uint8_t>(held_.data(), held_size_));
    held_size_ = 0;
  }
}

}  // namespace uavtrack::driver::emulator
