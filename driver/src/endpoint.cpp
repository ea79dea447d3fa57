#include "uavtrack/driver/endpoint.hpp"

#include <charconv>

namespace uavtrack::driver {

std::optional<Ipv4> parse_ipv4(std::string_view text) {
  Ipv4 ip{};
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (std::size_t i = 0; i < ip.size(); ++i) {
    if (i > 0) {
      if (p == end || *p != '.') return std::nullopt;
      ++p;
    }
    if (p == end || *p < '0' || *p > '9') return std::nullopt;
    unsigned value = 0;
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc{} || value > 255 || next - p > 3) return std::nullopt;
    ip[i] = static_cast<std::uint8_t>(value);
    p = next;
  }
  if (p != end) return std::nullopt;
  return ip;
}

std::string to_string(const Ipv4& ip) {
  std::string out;
  for (std::size_t i = 0; i < ip.size(); ++i) {
    if (i > 0) out += '.';
    out += std::to_string(ip[i]);
  }
  return out;
}

std::string to_string(const Endpoint& endpoint) {
  return to_string(endpoint.ip) + ":" + std::to_string(endpoint.port);
}

}  // namespace uavtrack::driver
