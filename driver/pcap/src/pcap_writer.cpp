#include "uavtrack/driver/pcap_writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "libpcap_functions.hpp"

namespace uavtrack::driver {

namespace {
constexpr std::size_t kFlushEvery = 32;  // records
}

PcapWriter::PcapWriter(const std::string& path) : path_(path), frame_(65536) {
  const LibPcapFunctions& lib = libpcap();
  if (!lib.error.empty()) {
    error_ = path + ": " + lib.error;
    return;
  }
  pcap_t* p = lib.open_dead_with_tstamp_precision(DLT_EN10MB, 65535, PCAP_TSTAMP_PRECISION_NANO);
  if (p == nullptr) {
    error_ = path + ": cannot create a pcap handle";
    return;
  }
  pcap_ = p;
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    error_ = path + ": " + std::strerror(errno);
    return;
  }
  pcap_dumper_t* d = lib.dump_fopen(p, file_);
  if (d == nullptr) {
    error_ = path + ": " + lib.geterr(p);
    std::fclose(file_);
    file_ = nullptr;
    return;
  }
  dumper_ = d;
  record_ends_.reserve(kFlushEvery + 1);
  record_ends_.push_back(bytes_);  // the file header
}

PcapWriter::~PcapWriter() {
  close();
  if (pcap_ != nullptr) libpcap().close(static_cast<pcap_t*>(pcap_));
}

bool PcapWriter::write(std::int64_t t_ns, const UdpDatagram& d) {
  if (!ok()) return false;
  const std::size_t n = build_udp_frame(frame_, d);
  if (n == 0) return false;
  pcap_pkthdr h{};
  h.ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  h.ts.tv_usec = static_cast<suseconds_t>(t_ns % 1'000'000'000);  // ns with nano precision
  h.caplen = h.len = static_cast<bpf_u_int32>(n);
  errno = 0;
  libpcap().dump(static_cast<u_char*>(dumper_), &h,
                 frame_.data());  // returns nothing: ask the stream
  ++records_;
  bytes_ += 16 + n;
  record_ends_.push_back(bytes_);
  if (!check_stream("writing")) return false;
  if (record_ends_.size() > kFlushEvery) return flush();
  return true;
}

bool PcapWriter::check_stream(const char* what) {
  if (std::ferror(file_) == 0) return true;
  return fail(errno != 0 ? errno : EIO, what);
}

bool PcapWriter::flush() {
  if (!ok()) return false;
  errno = 0;
  if (libpcap().dump_flush(static_cast<pcap_dumper_t*>(dumper_)) != 0)
    return fail(errno, "flushing");
  flushed_records_ = records_;
  flushed_bytes_ = bytes_;
  record_ends_.assign(1, bytes_);
  return true;
}

bool PcapWriter::close() {
  if (dumper_ == nullptr) return !failed_;
  if (!flush()) return false;  // fail() closed the file
  libpcap().dump_close(static_cast<pcap_dumper_t*>(dumper_));
  dumper_ = nullptr;
  file_ = nullptr;
  return true;
}

bool PcapWriter::fail(int err, const char* what) {
  failed_ = true;
  // Closing writes what the stream still buffers, as far as it goes; then the file is cut back to
  // the last record that is whole in it.
  libpcap().dump_close(static_cast<pcap_dumper_t*>(dumper_));
  dumper_ = nullptr;
  file_ = nullptr;
  std::uint64_t keep_bytes = flushed_bytes_;
  std::uint64_t keep_records = flushed_records_;
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
  struct stat st = {};
  if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    const auto size = static_cast<std::uint64_t>(st.st_size);
    // record_ends_[0] is where the flushed part ends; each later entry ends one more record.
    for (std::size_t i = 0; i < record_ends_.size(); ++i) {
      if (record_ends_[i] > size) break;
      keep_bytes = record_ends_[i];
      keep_records = flushed_records_ + i;
    }
    if (size < 24) keep_bytes = 0;  // not even the file header made it
    if (::ftruncate(fd, static_cast<off_t>(keep_bytes)) != 0) keep_bytes = size;
  }
  if (fd >= 0) ::close(fd);
  records_ = keep_records;
  bytes_ = keep_bytes;
  error_ = path_ + ": " + what + " failed (" + std::strerror(err) + "); the file keeps the " +
           std::to_string(records_) + " whole records written before";
  return false;
}

}  // namespace uavtrack::driver
