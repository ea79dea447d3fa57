#include "uavtrack/driver/capture_source.hpp"

#include <arpa/inet.h>

namespace uavtrack::driver {

std::optional<std::uint32_t> parse_ipv4_host_order(const std::string& dotted) {
  in_addr a{};
  if (inet_pton(AF_INET, dotted.c_str(), &a) != 1) return std::nullopt;
  return ntohl(a.s_addr);
}

CaptureSource::CaptureSource(const std::string& path, const CaptureFilter& filter)
    : reader_(path), filter_(filter) {
  if (!reader_.ok()) {
    error_ = reader_.error();
  } else if (!is_supported(reader_.link_type())) {
    error_ = path + ": unsupported link type " + std::to_string(reader_.link_type()) +
             " (supported: Ethernet with VLAN tags, Linux cooked v1 and v2, raw IPv4, BSD "
             "loopback)";
  }
}

double CaptureSource::progress() const {
  return reader_.file_size() > 0
             ? static_cast<double>(reader_.offset()) / static_cast<double>(reader_.file_size())
             : 0.0;
}

bool CaptureSource::next(CapturedDatagram& d) {
  if (!error_.empty()) return false;
  PcapRecord r;
  for (;;) {
    const PcapReader::Next n = reader_.next(r);
    if (n == PcapReader::Next::end) return false;
    if (n == PcapReader::Next::error) {
      error_ = reader_.error();
      return false;
    }
    ++counters_.records;
    if (r.bytes.size() < r.original_length) ++counters_.truncated_records;
    const auto udp = extract_udp(reader_.link_type(), r.bytes);
    if (!udp) {
      ++counters_.skipped_frames[static_cast<std::size_t>(udp.error())];
      continue;
    }
    if (udp->dst_port != filter_.data_port) {
      ++counters_.other_port;
      continue;
    }
    if (filter_.source_ip && udp->src_ip != *filter_.source_ip) {
      ++counters_.other_source;
      continue;
    }
    ++counters_.datagrams;
    d.capture_ns = r.t_ns;
    d.record = r.index;
    d.udp = *udp;
    return true;
  }
}

}  // namespace uavtrack::driver
