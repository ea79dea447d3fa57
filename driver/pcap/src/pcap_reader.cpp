#include "uavtrack/driver/pcap_reader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "libpcap_functions.hpp"

namespace uavtrack::driver {

struct PcapReader::Handle {
  const LibPcapFunctions& lib;
  pcap_t* pcap;
  std::vector<char> buffer;  // stdio buffer of the file: large reads instead of 4 KiB ones
};

PcapReader::PcapReader(const std::string& path) : path_(path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    error_ = path + ": " + ec.message();
    return;
  }
  file_size_ = static_cast<std::int64_t>(size);
  if (size == 0) {
    error_ = path + ": empty file, not a capture";
    return;
  }
  const LibPcapFunctions& lib = libpcap();
  if (!lib.error.empty()) {
    error_ = path + ": " + lib.error;
    return;
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    error_ = path + ": " + std::strerror(errno);
    return;
  }
  std::vector<char> buffer(1 << 20);
  std::setvbuf(f, buffer.data(), _IOFBF, buffer.size());
  char err[PCAP_ERRBUF_SIZE] = {};
  pcap_t* p = lib.fopen_offline_with_tstamp_precision(f, PCAP_TSTAMP_PRECISION_NANO, err);
  if (p == nullptr) {
    std::fclose(f);
    error_ = path + ": not a readable pcap or pcapng capture (" + err + ")";
    return;
  }
  handle_ = new Handle{lib, p, std::move(buffer)};
  link_type_ = lib.datalink(p);
  // Classic pcap: records follow a 24-byte file header, each with a 16-byte header, so offsets are
  // counted without asking the file (an lseek per record). pcapng blocks vary: ask at errors only.
  classic_ = lib.major_version(p) == 2 && static_cast<std::int64_t>(size) >= 24;
  offset_ = 24;
}

PcapReader::~PcapReader() {
  if (handle_ != nullptr) handle_->lib.close(handle_->pcap);
  delete handle_;
}

std::int64_t PcapReader::offset() const {
  if (handle_ == nullptr) return 0;
  if (classic_) return offset_;
  FILE* f = handle_->lib.file(handle_->pcap);
  return f != nullptr ? static_cast<std::int64_t>(std::ftell(f)) : 0;
}

PcapReader::Next PcapReader::next(PcapRecord& r) {
  if (handle_ == nullptr) return Next::error;
  pcap_pkthdr* header = nullptr;
  const u_char* data = nullptr;
  const std::int64_t before = classic_ ? offset_ : -1;
  const auto stop = [&](const std::string& reason) {
    error_ = path_ + ": record " + std::to_string(records_ + 1) + " at byte offset " +
             std::to_string(before >= 0 ? before : offset()) + ": " + reason;
    return Next::error;
  };
  const int rc = handle_->lib.next_ex(handle_->pcap, &header, &data);
  if (rc == PCAP_ERROR_BREAK) return Next::end;
  if (rc != 1) return stop(handle_->lib.geterr(handle_->pcap));
  // ns: opened with nano precision. A pcapng interface may declare any time resolution, so a
  // corrupt one can put the time beyond what int64 nanoseconds hold (1678 to 2262).
  std::int64_t t_ns = 0;
  if (__builtin_mul_overflow(static_cast<std::int64_t>(header->ts.tv_sec), 1'000'000'000, &t_ns) ||
      __builtin_add_overflow(t_ns, static_cast<std::int64_t>(header->ts.tv_usec), &t_ns))
    return stop("capture time " + std::to_string(header->ts.tv_sec) +
                " s since 1970 is out of range (int64 nanoseconds hold 1678 to 2262)");
  ++records_;
  offset_ += 16 + static_cast<std::int64_t>(header->caplen);
  r.index = records_;
  r.t_ns = t_ns;
  r.original_length = header->len;
  r.bytes = {data, header->caplen};
  return Next::record;
}

}  // namespace uavtrack::driver
