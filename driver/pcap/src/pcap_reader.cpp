#include "uavtrack/driver/pcap_reader.hpp"

#include <pcap/pcap.h>

#include <cstdio>
#include <filesystem>

namespace uavtrack::driver {

struct PcapReader::Handle {
  pcap_t* pcap;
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
  char err[PCAP_ERRBUF_SIZE] = {};
  pcap_t* p = pcap_open_offline_with_tstamp_precision(path.c_str(), PCAP_TSTAMP_PRECISION_NANO, err);
  if (p == nullptr) {
    error_ = path + ": not a readable pcap or pcapng capture (" + err + ")";
    return;
  }
  handle_ = new Handle{p};
  link_type_ = pcap_datalink(p);
}

PcapReader::~PcapReader() {
  if (handle_ != nullptr) pcap_close(handle_->pcap);
  delete handle_;
}

std::int64_t PcapReader::offset() const {
  if (handle_ == nullptr) return 0;
  FILE* f = pcap_file(handle_->pcap);
  return f != nullptr ? static_cast<std::int64_t>(std::ftell(f)) : 0;
}

PcapReader::Next PcapReader::next(PcapRecord& r) {
  if (handle_ == nullptr) return Next::error;
  pcap_pkthdr* header = nullptr;
  const u_char* data = nullptr;
  const std::int64_t before = offset();
  const int rc = pcap_next_ex(handle_->pcap, &header, &data);
  if (rc == PCAP_ERROR_BREAK) return Next::end;
  if (rc != 1) {
    error_ = path_ + ": record " + std::to_string(records_ + 1) + " at byte offset " +
             std::to_string(before) + ": " + pcap_geterr(handle_->pcap);
    return Next::error;
  }
  ++records_;
  r.index = records_;
  r.t_ns = static_cast<std::int64_t>(header->ts.tv_sec) * 1'000'000'000 +
           static_cast<std::int64_t>(header->ts.tv_usec);  // ns: opened with nano precision
  r.original_length = header->len;
  r.bytes = {data, header->caplen};
  return Next::record;
}

}  // namespace uavtrack::driver
