#pragma once
// A pcap writer that starts a new file when the current one reaches a size or an age:
// BASE-0000.pcap, BASE-0001.pcap, ... (or just the given name without rotation). A failed write
// (see PcapWriter) or a file that cannot be opened ends the writing: ok() turns false and error()
// says why; the files written stay readable.

#include <cstdint>
#include <memory>
#include <string>

#include "uavtrack/driver/pcap_writer.hpp"

namespace uavtrack::driver {

struct RotationPolicy {
  std::uint64_t max_bytes = 0;  // 0: no size limit
  std::int64_t max_age_ns = 0;  // 0: no time limit (capture-time age of the file)
};

class RotatingPcapWriter {
 public:
  RotatingPcapWriter(std::string path, RotationPolicy policy);
  bool ok() const { return writer_ && writer_->ok(); }
  const std::string& error() const { return error_; }
  bool write(std::int64_t t_ns, const UdpDatagram& d);
  bool flush();
  // Closes the current file; false (error() says why) if any write failed.
  bool close();
  const std::string& current_path() const { return current_; }
  std::uint64_t files() const { return files_; }
  std::uint64_t records() const { return records_; }  // in the files, as written

 private:
  bool open_next();
  std::string name(std::uint64_t index) const;

  std::string path_;
  RotationPolicy policy_;
  std::unique_ptr<PcapWriter> writer_;
  std::string current_;
  std::string error_;
  std::int64_t opened_ns_ = -1;
  std::uint64_t files_ = 0;
  std::uint64_t records_ = 0;
};

}  // namespace uavtrack::driver
