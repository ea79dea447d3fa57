#include "lcm_url.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>

#include "uavtrack/driver/endpoint.hpp"

namespace uavtrack::config {

namespace {

std::optional<long long> integer(std::string_view s) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<double> number(std::string_view s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

// "port" of a host:port or address:port; empty error when fine.
std::string check_port(std::string_view text, std::uint16_t& port) {
  const auto v = integer(text);
  if (!v || *v < 1 || *v > 65535) return "port '" + std::string(text) + "' is not in 1-65535";
  port = static_cast<std::uint16_t>(*v);
  return {};
}

std::string check_multicast(LcmUrl& u) {
  const std::string network = u.network.empty() ? "239.255.76.67:7667" : u.network;
  const std::size_t colon = network.find(':');
  if (colon == std::string_view::npos)
    return "multicast group '" + std::string(network) + "' without a port (GROUP:PORT)";
  const std::string group(network.substr(0, colon));
  const auto ip = driver::parse_ipv4(group);
  if (!ip) return "'" + group + "' is not an IPv4 address";
  if (((*ip)[0] & 0xF0) != 0xE0) return group + " is not a multicast address (224.0.0.0/4)";
  if (std::string e = check_port(std::string_view(network).substr(colon + 1), u.port); !e.empty())
    return e;
  for (const auto& [key, value] : u.options) {
    if (key == "ttl") {
      const auto v = integer(value);
      if (!v || *v < 0 || *v > 255) return "ttl '" + value + "' is not in 0-255";
    } else if (key == "recv_buf_size") {
      const auto v = integer(value);
      if (!v || *v < 1 || *v > (1LL << 30)) return "recv_buf_size '" + value + "' is not in 1-2^30";
    } else {
      return "unknown option '" + key + "' (" + u.provider + " takes ttl and recv_buf_size)";
    }
  }
  return {};
}

std::string check_file(const LcmUrl& u) {
  if (u.network.empty()) return "no log file path (file://PATH)";
  for (const auto& [key, value] : u.options) {
    if (key == "mode") {
      if (value != "r" && value != "w" && value != "a")
        return "mode '" + value + "' is not r, w or a";
    } else if (key == "speed") {
      const auto v = number(value);
      if (!v || *v < 0.0) return "speed '" + value + "' is not a number of 0 or more";
    } else if (key == "start_timestamp") {
      if (!integer(value)) return "start_timestamp '" + value + "' is not an integer";
    } else {
      return "unknown option '" + key + "' (file takes mode, speed and start_timestamp)";
    }
  }
  return {};
}

std::string check_tcpq(LcmUrl& u) {
  if (!u.options.empty())
    return "unknown option '" + u.options.front().first + "' (tcpq takes none)";
  const std::size_t colon = u.network.find(':');
  const std::string host = u.network.substr(0, colon);
  if (host.empty()) return "no server host (tcpq://HOST:PORT)";
  u.port = 7700;
  if (colon != std::string::npos)
    return check_port(std::string_view(u.network).substr(colon + 1), u.port);
  return {};
}

}  // namespace

LcmUrlParse parse_lcm_url(const std::string& text) {
  LcmUrlParse out;
  const std::size_t scheme_end = text.find("://");
  if (scheme_end == std::string::npos || scheme_end == 0) {
    out.error = "no provider (PROVIDER://...)";
    return out;
  }
  LcmUrl u;
  u.provider = text.substr(0, scheme_end);
  const std::string rest = text.substr(scheme_end + 3);
  const std::size_t query = rest.find('?');
  u.network = rest.substr(0, query);
  if (query != std::string::npos) {
    std::string_view options = std::string_view(rest).substr(query + 1);
    while (!options.empty()) {
      const std::size_t amp = options.find_first_of("&?");
      const std::string_view item = options.substr(0, amp);
      options = amp == std::string_view::npos ? std::string_view() : options.substr(amp + 1);
      if (item.empty()) continue;
      const std::size_t eq = item.find('=');
      u.options.emplace_back(std::string(item.substr(0, eq)),
                             eq == std::string_view::npos ? "" : std::string(item.substr(eq + 1)));
    }
  }
  std::string error;
  if (u.provider == "udpm" || u.provider == "mpudpm") {
    error = check_multicast(u);
  } else if (u.provider == "memq") {
    if (!u.network.empty() || !u.options.empty()) error = "memq takes no address or options";
  } else if (u.provider == "file") {
    error = check_file(u);
  } else if (u.provider == "tcpq") {
    error = check_tcpq(u);
  } else {
    error = "unknown provider '" + u.provider + "' (udpm, mpudpm, memq, file or tcpq)";
  }
  if (!error.empty()) {
    out.error = error;
    return out;
  }
  out.url = std::move(u);
  return out;
}

}  // namespace uavtrack::config
