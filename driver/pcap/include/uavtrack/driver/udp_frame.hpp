#pragma once
// From a captured link-layer frame to the UDP datagram inside it (sans-IO). Used by pcap replay
// and, in reverse, by the pcap writer.

#include <cstdint>
#include <span>
#include <string_view>

#include "uavtrack/driver/result.hpp"

namespace uavtrack::driver {

// Link-layer header types as libpcap's pcap_datalink() reports them.
enum class LinkType : int {
  bsd_loopback = 0,    // DLT_NULL: 4-byte address family in host byte order
  ethernet = 1,        // DLT_EN10MB, with any number of 802.1Q / 802.1ad tags
  raw = 12,            // DLT_RAW (LINKTYPE_RAW 101 in files): the IP header first
  raw_alt = 14,        // DLT_RAW on some BSDs
  openbsd_loop = 108,  // DLT_LOOP: address family in network byte order
  linux_sll = 113,     // Linux cooked capture v1
  ipv4 = 228,          // DLT_IPV4
  linux_sll2 = 276,    // Linux cooked capture v2
};

bool is_supported(int link_type);

// Why a frame holds no datagram for us.
enum class FrameSkip {
  truncated,       // shorter than its headers say
  not_ipv4,        // ARP, IPv6 and other network protocols
  bad_ip_header,   // version, header length or total length inconsistent
  ip_fragment,     // a fragment of a larger datagram (not reassembled)
  not_udp,         // TCP, ICMP and other transport protocols
  bad_udp_length,  // UDP length field inconsistent with the IP packet
  unsupported_link,
};
inline constexpr int kFrameSkipCount = 7;
std::string_view to_string(FrameSkip s);

struct UdpDatagram {
  std::uint32_t src_ip = 0;  // host byte order: 127.0.0.1 is 0x7F000001
  std::uint32_t dst_ip = 0;
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  std::span<const std::uint8_t> payload{};
};

Result<UdpDatagram, FrameSkip> extract_udp(int link_type, std::span<const std::uint8_t> frame);

// Writes Ethernet + IPv4 + UDP headers around payload into out; returns the frame size, or 0 if
// out is too small. The IPv4 header checksum is filled in; the UDP checksum is left 0 (none).
std::size_t build_udp_frame(std::span<std::uint8_t> out, const UdpDatagram& d);

inline constexpr std::size_t kUdpFrameOverhead = 14 + 20 + 8;

}  // namespace uavtrack::driver
