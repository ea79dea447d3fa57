#include "uavtrack/driver/udp_frame.hpp"

#include <cstring>

namespace uavtrack::driver {

namespace {
constexpr std::uint16_t kEtherIpv4 = 0x0800;
constexpr std::uint16_t kEtherVlan = 0x8100;
constexpr std::uint16_t kEtherQinQ = 0x88A8;
constexpr std::uint32_t kAfInet = 2;

std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] << 8 | p[1]); }
std::uint32_t be32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}
void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v);
}
void put32(std::uint8_t* p, std::uint32_t v) {
  put16(p, static_cast<std::uint16_t>(v >> 16));
  put16(p + 2, static_cast<std::uint16_t>(v));
}

// Offset of the IPv4 header within the frame, or the reason there is none.
Result<std::size_t, FrameSkip> network_offset(int link_type, std::span<const std::uint8_t> f) {
  switch (static_cast<LinkType>(link_type)) {
    case LinkType::ethernet: {
      std::size_t off = 12;
      for (;;) {
        if (f.size() < off + 2) return FrameSkip::truncated;
        const std::uint16_t type = be16(&f[off]);
        if (type == kEtherVlan || type == kEtherQinQ) {
          off += 4;
          continue;
        }
        if (type != kEtherIpv4) return FrameSkip::not_ipv4;
        return off + 2;
      }
    }
    case LinkType::linux_sll:
      if (f.size() < 16) return FrameSkip::truncated;
      if (be16(&f[14]) != kEtherIpv4) return FrameSkip::not_ipv4;
      return std::size_t{16};
    case LinkType::linux_sll2:
      if (f.size() < 20) return FrameSkip::truncated;
      if (be16(&f[0]) != kEtherIpv4) return FrameSkip::not_ipv4;
      return std::size_t{20};
    case LinkType::bsd_loopback:
    case LinkType::openbsd_loop: {
      if (f.size() < 4) return FrameSkip::truncated;
      std::uint32_t family = 0;
      if (static_cast<LinkType>(link_type) == LinkType::openbsd_loop) {
        family = be32(&f[0]);
      } else {
        std::memcpy(&family, f.data(), 4);  // host byte order of the capturing machine
        if (family != kAfInet && be32(&f[0]) == kAfInet) family = kAfInet;
      }
      if (family != kAfInet) return FrameSkip::not_ipv4;
      return std::size_t{4};
    }
    case LinkType::raw:
    case LinkType::raw_alt:
    case LinkType::ipv4:
      return std::size_t{0};
  }
  return FrameSkip::unsupported_link;
}
}  // namespace

bool is_supported(int link_type) {
  switch (static_cast<LinkType>(link_type)) {
    case LinkType::bsd_loopback:
    case LinkType::ethernet:
    case LinkType::raw:
    case LinkType::raw_alt:
    case LinkType::openbsd_loop:
    case LinkType::linux_sll:
    case LinkType::ipv4:
    case LinkType::linux_sll2:
      return true;
  }
  return false;
}

std::string_view to_string(FrameSkip s) {
  switch (s) {
    case FrameSkip::truncated:
      return "truncated frame";
    case FrameSkip::not_ipv4:
      return "not IPv4";
    case FrameSkip::bad_ip_header:
      return "bad IPv4 header";
    case FrameSkip::ip_fragment:
      return "IP fragment";
    case FrameSkip::not_udp:
      return "not UDP";
    case FrameSkip::bad_udp_length:
      return "bad UDP length";
    case FrameSkip::unsupported_link:
      return "unsupported link type";
  }
  return "unknown";
}

Result<UdpDatagram, FrameSkip> extract_udp(int link_type, std::span<const std::uint8_t> frame) {
  const auto off = network_offset(link_type, frame);
  if (!off) return off.error();
  const std::span<const std::uint8_t> ip = frame.subspan(*off);
  if (ip.size() < 20) return FrameSkip::truncated;
  if ((ip[0] >> 4) != 4) return FrameSkip::not_ipv4;
  const std::size_t ihl = std::size_t{ip[0] & 0x0Fu} * 4;
  const std::size_t total = be16(&ip[2]);
  if (ihl < 20 || total < ihl) return FrameSkip::bad_ip_header;
  if (ip.size() < total) return FrameSkip::truncated;
  const std::uint16_t frag = be16(&ip[6]);
  if ((frag & 0x2000u) != 0 || (frag & 0x1FFFu) != 0) return FrameSkip::ip_fragment;
  if (ip[9] != 17) return FrameSkip::not_udp;
  const std::span<const std::uint8_t> udp = ip.subspan(ihl, total - ihl);
  if (udp.size() < 8) return FrameSkip::truncated;
  const std::size_t udp_len = be16(&udp[4]);
  if (udp_len < 8 || udp_len > udp.size()) return FrameSkip::bad_udp_length;
  UdpDatagram d;
  d.src_ip = be32(&ip[12]);
  d.dst_ip = be32(&ip[16]);
  d.src_port = be16(&udp[0]);
  d.dst_port = be16(&udp[2]);
  d.payload = udp.subspan(8, udp_len - 8);
  return d;
}

std::size_t build_udp_frame(std::span<std::uint8_t> out, const UdpDatagram& d) {
  const std::size_t size = kUdpFrameOverhead + d.payload.size();
  if (out.size() < size || d.payload.size() > 65507) return 0;
  std::uint8_t* e = out.data();
  std::memset(e, 0, 12);  // locally administered zero MACs, as on the loopback interface
  put16(e + 12, kEtherIpv4);
  std::uint8_t* ip = e + 14;
  ip[0] = 0x45;
  ip[1] = 0;
  put16(ip + 2, static_cast<std::uint16_t>(20 + 8 + d.payload.size()));
  put16(ip + 4, 0);
  put16(ip + 6, 0x4000);  // don't fragment
  ip[8] = 64;
  ip[9] = 17;
  put16(ip + 10, 0);
  put32(ip + 12, d.src_ip);
  put32(ip + 16, d.dst_ip);
  std::uint32_t sum = 0;
  for (int i = 0; i < 20; i += 2) sum += be16(ip + i);
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  put16(ip + 10, static_cast<std::uint16_t>(~sum));
  std::uint8_t* udp = ip + 20;
  put16(udp, d.src_port);
  put16(udp + 2, d.dst_port);
  put16(udp + 4, static_cast<std::uint16_t>(8 + d.payload.size()));
  put16(udp + 6, 0);
  if (!d.payload.empty()) std::memcpy(udp + 8, d.payload.data(), d.payload.size());
  return size;
}

}  // namespace uavtrack::driver
