#include <catch2/catch.hpp>

#include "lcm_url.hpp"

using uavtrack::config::parse_lcm_url;

namespace {
std::string error_of(const std::string& url) {
  const auto r = parse_lcm_url(url);
  INFO(url);
  CHECK_FALSE(r.url.has_value());
  return r.error;
}
}  // namespace

TEST_CASE("the URLs the daemon is used with parse, with the port they use") {
  const auto udpm = parse_lcm_url("udpm://239.255.76.67:7667?ttl=0");
  REQUIRE(udpm.url);
  CHECK(udpm.url->provider == "udpm");
  CHECK(udpm.url->network == "239.255.76.67:7667");
  CHECK(udpm.url->port == 7667);
  REQUIRE(udpm.url->options.size() == 1);
  CHECK(udpm.url->options[0] == std::pair<std::string, std::string>("ttl", "0"));
  const auto buffered = parse_lcm_url("udpm://239.1.2.3:7000?ttl=1&recv_buf_size=4194304");
  REQUIRE(buffered.url);
  CHECK(buffered.url->options.size() == 2);
  const auto deflt = parse_lcm_url("udpm://");
  REQUIRE(deflt.url);
  CHECK(deflt.url->port == 7667);  // liblcm's default group
  REQUIRE(parse_lcm_url("memq://").url);
  REQUIRE(parse_lcm_url("file:///tmp/x.log?mode=w").url);
  const auto tcpq = parse_lcm_url("tcpq://localhost");
  REQUIRE(tcpq.url);
  CHECK(tcpq.url->port == 7700);
}

TEST_CASE("a URL liblcm would refuse or misread says what is wrong") {
  CHECK(error_of("udpm://239.255.76.67:99999") == "port '99999' is not in 1-65535");
  CHECK(error_of("udpm://239.255.76.67:0") == "port '0' is not in 1-65535");
  CHECK(error_of("udpm://239.255.76.67") ==
        "multicast group '239.255.76.67' without a port (GROUP:PORT)");
  CHECK(error_of("udpm://10.0.0.1:7667") == "10.0.0.1 is not a multicast address (224.0.0.0/4)");
  CHECK(error_of("udpm://239.255.76.300:7667") == "'239.255.76.300' is not an IPv4 address");
  CHECK(error_of("udpm://239.255.76.67:7667?ttl=256") == "ttl '256' is not in 0-255");
  CHECK(error_of("udpm://239.255.76.67:7667?tll=0") ==
        "unknown option 'tll' (udpm takes ttl and recv_buf_size)");
  CHECK(error_of("udp://239.255.76.67:7667") ==
        "unknown provider 'udp' (udpm, mpudpm, memq, file or tcpq)");
  CHECK(error_of("239.255.76.67:7667") == "no provider (PROVIDER://...)");
  CHECK(error_of("memq://x") == "memq takes no address or options");
  CHECK(error_of("file://") == "no log file path (file://PATH)");
  CHECK(error_of("file:///tmp/x.log?mode=x") == "mode 'x' is not r, w or a");
  CHECK(error_of("tcpq://host:70000") == "port '70000' is not in 1-65535");
}
