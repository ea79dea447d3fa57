#pragma once
// A packet source over a capture file: the UDP datagrams sent to the Livox data port (optionally
// from one source IP), in file order, with everything else counted by reason.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "uavtrack/driver/pcap_reader.hpp"
#include "uavtrack/driver/protocol_constants.hpp"
#include "uavtrack/driver/udp_frame.hpp"

namespace uavtrack::driver {

struct CaptureFilter {
  std::uint16_t data_port = protocol::kHostDataPort;  // destination port of point data
  std::optional<std::uint32_t> source_ip;             // host byte order
};

struct CaptureCounters {
  std::uint64_t records = 0;
  std::uint64_t datagrams = 0;                                  // passed the filter
  std::array<std::uint64_t, kFrameSkipCount> skipped_frames{};  // by FrameSkip
  std::uint64_t other_port = 0;
  std::uint64_t other_source = 0;
  std::uint64_t truncated_records = 0;  // captured shorter than on the wire (snap length)
};

struct CapturedDatagram {
  std::int64_t capture_ns = 0;
  std::uint64_t record = 0;
  UdpDatagram udp;
};

class CaptureSource {
 public:
  CaptureSource(const std::string& path, const CaptureFilter& filter);

  // Opening problems (missing file, not a capture, unsupported link type): error() says which.
  bool ok() const { return error_.empty(); }
  // Next datagram for us; false at the end of the file or at damage (error() then says where).
  bool next(CapturedDatagram& d);
  const std::string& error() const { return error_; }
  const CaptureCounters& counters() const { return counters_; }
  double progress() const;  // share of the file read, 0..1

 private:
  PcapReader reader_;
  CaptureFilter filter_;
  CaptureCounters counters_;
  std::string error_;
};

// "a.b.c.d" as a host-order integer (127.0.0.1 is 0x7F000001).
std::optional<std::uint32_t> parse_ipv4_host_order(const std::string& dotted);

}  // namespace uavtrack::driver
