#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "uavtrack/driver/udp_frame.hpp"

using namespace uavtrack::driver;

namespace {
const std::vector<std::uint8_t> kPayload = {1, 2, 3, 4, 5, 6, 7};

UdpDatagram datagram() { return UdpDatagram{0x7F000002, 0x7F000001, 60001, 56001, kPayload}; }

// An Ethernet frame around the payload, as build_udp_frame makes it.
std::vector<std::uint8_t> ethernet_frame() {
  std::vector<std::uint8_t> f(kUdpFrameOverhead + kPayload.size());
  REQUIRE(build_udp_frame(f, datagram()) == f.size());
  return f;
}

// The IPv4 packet alone (the Ethernet header stripped).
std::vector<std::uint8_t> ip_packet() {
  const auto f = ethernet_frame();
  return {f.begin() + 14, f.end()};
}

void check_datagram(const Result<UdpDatagram, FrameSkip>& r) {
  REQUIRE(r.has_value());
  CHECK(r->src_ip == 0x7F000002);
  CHECK(r->dst_ip == 0x7F000001);
  CHECK(r->src_port == 60001);
  CHECK(r->dst_port == 56001);
  CHECK(std::vector<std::uint8_t>(r->payload.begin(), r->payload.end()) == kPayload);
}

std::vector<std::uint8_t> with_prefix(std::vector<std::uint8_t> prefix,
                                      const std::vector<std::uint8_t>& rest) {
  prefix.insert(prefix.end(), rest.begin(), rest.end());
  return prefix;
}
}  // namespace

TEST_CASE("a built Ethernet frame has a valid IPv4 checksum and extracts back") {
  const auto f = ethernet_frame();
  std::uint32_t sum = 0;  // the one's-complement sum over a header with its checksum is 0xFFFF
  for (int i = 14; i < 34; i += 2) sum += static_cast<std::uint32_t>(f[i] << 8 | f[i + 1]);
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  CHECK(sum == 0xFFFF);
  check_datagram(extract_udp(static_cast<int>(LinkType::ethernet), f));
}

TEST_CASE("every supported link type yields the datagram") {
  const auto ip = ip_packet();
  check_datagram(extract_udp(static_cast<int>(LinkType::raw), ip));
  check_datagram(extract_udp(static_cast<int>(LinkType::raw_alt), ip));
  check_datagram(extract_udp(static_cast<int>(LinkType::ipv4), ip));
  // BSD loopback: AF_INET (2) in host byte order; OpenBSD's DLT_LOOP: network order.
  std::vector<std::uint8_t> af(4);
  const std::uint32_t inet = 2;
  std::memcpy(af.data(), &inet, 4);
  check_datagram(extract_udp(static_cast<int>(LinkType::bsd_loopback), with_prefix(af, ip)));
  check_datagram(
      extract_udp(static_cast<int>(LinkType::openbsd_loop), with_prefix({0, 0, 0, 2}, ip)));
  // Linux cooked v1: 16 bytes, protocol at 14. v2: 20 bytes, protocol first.
  std::vector<std::uint8_t> sll(16, 0);
  sll[14] = 0x08;
  check_datagram(extract_udp(static_cast<int>(LinkType::linux_sll), with_prefix(sll, ip)));
  std::vector<std::uint8_t> sll2(20, 0);
  sll2[0] = 0x08;
  check_datagram(extract_udp(static_cast<int>(LinkType::linux_sll2), with_prefix(sll2, ip)));
  // Ethernet with an 802.1Q tag and with a stacked 802.1ad + 802.1Q pair.
  const auto f = ethernet_frame();
  std::vector<std::uint8_t> tagged(f.begin(), f.begin() + 12);
  for (std::uint8_t b : {0x81, 0x00, 0x00, 0x05}) tagged.push_back(b);
  tagged.insert(tagged.end(), f.begin() + 12, f.end());
  check_datagram(extract_udp(static_cast<int>(LinkType::ethernet), tagged));
  std::vector<std::uint8_t> qinq(f.begin(), f.begin() + 12);
  for (std::uint8_t b : {0x88, 0xA8, 0x00, 0x07, 0x81, 0x00, 0x00, 0x05}) qinq.push_back(b);
  qinq.insert(qinq.end(), f.begin() + 12, f.end());
  check_datagram(extract_udp(static_cast<int>(LinkType::ethernet), qinq));
  CHECK(is_supported(276));
  CHECK_FALSE(is_supported(147));
}

TEST_CASE("frames that hold no datagram are classified") {
  auto f = ethernet_frame();
  CHECK(extract_udp(147, f).error() == FrameSkip::unsupported_link);
  CHECK(extract_udp(1, std::span(f).first(20)).error() == FrameSkip::truncated);
  auto arp = f;
  arp[12] = 0x08;
  arp[13] = 0x06;
  CHECK(extract_udp(1, arp).error() == FrameSkip::not_ipv4);
  auto v6 = f;
  v6[14] = 0x65;
  CHECK(extract_udp(1, v6).error() == FrameSkip::not_ipv4);
  auto short_ihl = f;
  short_ihl[14] = 0x44;
  CHECK(extract_udp(1, short_ihl).error() == FrameSkip::bad_ip_header);
  auto fragment = f;
  fragment[20] = 0x20;  // more fragments
  CHECK(extract_udp(1, fragment).error() == FrameSkip::ip_fragment);
  auto later_fragment = f;
  later_fragment[20] = 0x00;
  later_fragment[21] = 0x10;  // offset 16 * 8 bytes
  CHECK(extract_udp(1, later_fragment).error() == FrameSkip::ip_fragment);
  auto tcp = f;
  tcp[23] = 6;
  CHECK(extract_udp(1, tcp).error() == FrameSkip::not_udp);
  auto udp_long = f;
  udp_long[38] = 0x10;  // UDP length 4096 > packet
  CHECK(extract_udp(1, udp_long).error() == FrameSkip::bad_udp_length);
  auto cut = f;
  cut.pop_back();  // the IP total length says one byte more than captured
  CHECK(extract_udp(1, cut).error() == FrameSkip::truncated);
  CHECK(to_string(FrameSkip::ip_fragment) == "IP fragment");
}

TEST_CASE("build_udp_frame refuses a buffer that is too small") {
  std::vector<std::uint8_t> small(kUdpFrameOverhead + kPayload.size() - 1);
  CHECK(build_udp_frame(small, datagram()) == 0);
}
