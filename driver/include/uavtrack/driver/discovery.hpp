#pragma once
// Listing the Livox devices that broadcast within a time.

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/driver/commands.hpp"
#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::driver {

struct DiscoveredDevice {
  std::string broadcast_code;
  DeviceType type = DeviceType::horizon;
  Endpoint from;  // the broadcast's source: the device IP and its command port
  std::uint64_t broadcasts = 0;
  bool operator==(const DiscoveredDevice&) const = default;
};

// Sans-IO: collects broadcasts, one entry per (broadcast code, IP), in order of first hearing.
class DiscoveryList {
 public:
  // True if the datagram is a broadcast from a device not heard before.
  bool add(const Endpoint& from, std::span<const std::uint8_t> datagram);
  [[nodiscard]] const std::vector<DiscoveredDevice>& devices() const { return devices_; }
  [[nodiscard]] std::uint64_t ignored() const { return ignored_; }  // not a broadcast frame

 private:
  std::vector<DiscoveredDevice> devices_;
  std::uint64_t ignored_ = 0;
};

struct DiscoveryOptions {
  std::string bind = "0.0.0.0";
  std::uint16_t port = protocol::kHostBroadcastPort;  // 0: an ephemeral port (tests)
};

// A listener on the broadcast port. Binding happens in the constructor (std::system_error on
// failure), so that port() is known before listening starts.
class Discoverer {
 public:
  explicit Discoverer(const DiscoveryOptions& options);
  ~Discoverer();
  Discoverer(const Discoverer&) = delete;
  Discoverer& operator=(const Discoverer&) = delete;

  [[nodiscard]] std::uint16_t port() const;
  // Listens for `duration`, then returns every device heard so far.
  std::vector<DiscoveredDevice> listen_for(std::chrono::milliseconds duration);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Listens on options.bind:options.port for `timeout` and lists the devices heard.
std::vector<DiscoveredDevice> discover(const DiscoveryOptions& options,
                                       std::chrono::milliseconds timeout);

}  // namespace uavtrack::driver
