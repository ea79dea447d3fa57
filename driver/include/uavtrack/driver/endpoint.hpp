#pragma once
// IPv4 endpoints as the protocol carries them, and the sink the sans-IO logic writes datagrams to.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace uavtrack::driver {

// Dotted order: 192.168.1.50 is {192, 168, 1, 50}.
using Ipv4 = std::array<std::uint8_t, 4>;

struct Endpoint {
  Ipv4 ip{};
  std::uint16_t port = 0;
  bool operator==(const Endpoint&) const = default;
};

// "a.b.c.d" to an address; nullopt unless four decimal octets 0..255.
std::optional<Ipv4> parse_ipv4(std::string_view text);
std::string to_string(const Ipv4& ip);
std::string to_string(const Endpoint& endpoint);  // "a.b.c.d:port"
// 127.0.0.0/8.
constexpr bool is_loopback(const Ipv4& ip) { return ip[0] == 127; }

// Where the protocol logic puts the datagrams it wants sent; the socket layer sends them.
class DatagramSink {
 public:
  virtual ~DatagramSink() = default;
  virtual void send(const Endpoint& to, std::span<const std::uint8_t> datagram) = 0;
};

}  // namespace uavtrack::driver
