#pragma once
// LCM URLs (provider://network?option=value&...) checked the way liblcm 1.3 reads them, before
// liblcm sees them: liblcm takes a port of 99999 or an unknown option with a warning on stderr at
// best, and fails only when the daemon starts. `uavtrack run --check-config` and `uavtrack run`
// both call parse_lcm_url.
//
// Providers: udpm and mpudpm (UDP multicast: a group address in 224.0.0.0/4 and a port; options
// ttl 0-255 and recv_buf_size), memq (in-process), file (an LCM log: mode r, w or a; speed;
// start_timestamp) and tcpq (host[:port]).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace uavtrack::config {

struct LcmUrl {
  std::string provider;
  std::string network;  // what lies between "://" and "?"
  std::vector<std::pair<std::string, std::string>> options;
  std::uint16_t port = 0;  // udpm, mpudpm, tcpq: the UDP or TCP port; 0 otherwise
};

struct LcmUrlParse {
  std::optional<LcmUrl> url;
  std::string error;  // what is wrong, when url is empty
};

LcmUrlParse parse_lcm_url(const std::string& text);

}  // namespace uavtrack::config
