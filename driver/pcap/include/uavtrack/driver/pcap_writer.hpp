#pragma once
// Writes UDP datagrams into a pcap file (Ethernet link type, nanosecond timestamps) through
// libpcap's dump API: no capture device and no privileges are needed.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/driver/udp_frame.hpp"

namespace uavtrack::driver {

class PcapWriter {
 public:
  // Opens path for writing; on failure ok() is false and error() says why.
  explicit PcapWriter(const std::string& path);
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  bool ok() const { return dumper_ != nullptr; }
  const std::string& error() const { return error_; }
  // Writes one datagram captured at t_ns (ns since the epoch). False if it could not.
  bool write(std::int64_t t_ns, const UdpDatagram& d);
  void flush();
  std::uint64_t records() const { return records_; }
  std::uint64_t bytes_written() const { return bytes_; }

 private:
  void* pcap_ = nullptr;    // pcap_t
  void* dumper_ = nullptr;  // pcap_dumper_t
  std::vector<std::uint8_t> frame_;
  std::uint64_t records_ = 0;
  std::uint64_t bytes_ = 24;  // the file header
  std::string error_;
};

}  // namespace uavtrack::driver
