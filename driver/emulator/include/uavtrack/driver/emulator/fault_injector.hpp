#pragma once
// Faults on the emulator's data stream: loss, reordering, duplicates, corrupted bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>

#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::driver::emulator {

// Probabilities per datagram, 0..1.
struct FaultConfig {
  double loss = 0.0;       // not sent
  double reorder = 0.0;    // held back and sent after the next datagram
  double duplicate = 0.0;  // sent twice
  double corrupt = 0.0;    // one byte changed
  bool operator==(const FaultConfig&) const = default;
};

struct FaultStats {
  std::uint64_t dropped = 0;
  std::uint64_t reordered = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t corrupted = 0;
};

class FaultInjector {
 public:
  explicit FaultInjector(std::uint64_t seed, FaultConfig config = {});

  void set_config(const FaultConfig& config) { config_ = config; }
  [[nodiscard]] const FaultConfig& config() const { return config_; }
  [[nodiscard]] const FaultStats& stats() const { return stats_; }

  // Sends one datagram (at most 2048 bytes) to `sink` through the faults.
  void send(DatagramSink& sink, const Endpoint& to, std::span<const std::uint8_t> datagram);
  // Forgets a held-back datagram (the link went down).
  void discard_held() { held_size_ = 0; }

 private:
  bool chance(double p);

  FaultConfig config_;
  FaultStats stats_;
  std::mt19937_64 rng_;
  std::array<std::uint8_t, 2048> held_{};
  std::size_t held_size_ = 0;
  Endpoint held_to_;
  std::array<std::uint8_t, 2048> scratch_{};
};

}  // namespace uavtrack::driver::emulator
