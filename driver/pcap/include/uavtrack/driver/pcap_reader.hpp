#pragma once
// Streaming reader of pcap and pcapng captures through libpcap: one record at a time, so memory
// does not grow with the file.

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace uavtrack::driver {

struct PcapRecord {
  std::int64_t t_ns = 0;    // capture time, ns since the epoch
  std::uint64_t index = 0;  // 1 for the first record
  std::uint32_t original_length = 0;
  std::span<const std::uint8_t> bytes{};  // valid until the next call to next()
};

class PcapReader {
 public:
  enum class Next { record, end, error };

  // Opens path; on failure ok() is false and error() names the file and the reason.
  explicit PcapReader(const std::string& path);
  ~PcapReader();
  PcapReader(const PcapReader&) = delete;
  PcapReader& operator=(const PcapReader&) = delete;

  bool ok() const { return handle_ != nullptr; }
  int link_type() const { return link_type_; }
  // record: r is filled. end: the file ended cleanly. error: error() names the file, the record
  // number and the byte offset where reading stopped.
  Next next(PcapRecord& r);
  const std::string& error() const { return error_; }
  std::uint64_t records() const { return records_; }
  // Byte offset of the next record (pcapng: of the reader, which may be ahead).
  std::int64_t offset() const;
  std::int64_t file_size() const { return file_size_; }

 private:
  struct Handle;
  std::string path_;
  Handle* handle_ = nullptr;
  int link_type_ = -1;
  std::uint64_t records_ = 0;
  std::int64_t file_size_ = 0;
  bool classic_ = false;     // classic pcap rather than pcapng
  std::int64_t offset_ = 0;  // classic pcap: where the next record starts
  std::string error_;
};

}  // namespace uavtrack::driver
