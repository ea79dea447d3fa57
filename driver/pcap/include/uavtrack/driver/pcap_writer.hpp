#pragma once
// Writes UDP datagrams into a pcap file (Ethernet link type, nanosecond timestamps) through
// libpcap's dump API: no capture device and no privileges are needed.
//
// Every write is checked. When one fails (a full disk, a file size limit), the writer closes the
// file and cuts it back to its last whole record, so that what was written stays readable; error()
// says what failed and how many records the file keeps. Records are flushed to the file every 32
// records, so a crash loses at most those.

#include <cstdint>
#include <cstdio>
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

  // Open, and no write has failed.
  bool ok() const { return dumper_ != nullptr && !failed_; }
  // A write failed: the file is closed and holds records() whole records.
  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }
  // Writes one datagram captured at t_ns (ns since the epoch). False if it could not.
  bool write(std::int64_t t_ns, const UdpDatagram& d);
  // Hands the buffered records to the file; false if that failed.
  bool flush();
  // Flushes and closes the file (also done by the destructor); false if a write failed.
  bool close();
  std::uint64_t records() const { return records_; }
  std::uint64_t bytes_written() const { return bytes_; }

 private:
  bool fail(int err, const char* what);
  bool check_stream(const char* what);

  std::string path_;
  void* pcap_ = nullptr;    // pcap_t
  void* dumper_ = nullptr;  // pcap_dumper_t
  std::FILE* file_ = nullptr;
  std::vector<std::uint8_t> frame_;
  std::uint64_t records_ = 0;
  std::uint64_t bytes_ = 24;  // the file header
  // Records known to be in the file (at the last successful flush), and the end offsets of the
  // records written since, to cut the file back to after a failure.
  std::uint64_t flushed_records_ = 0;
  std::uint64_t flushed_bytes_ = 0;
  std::vector<std::uint64_t> record_ends_;
  bool failed_ = false;
  std::string error_;
};

}  // namespace uavtrack::driver
