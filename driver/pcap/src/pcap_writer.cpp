#include "uavtrack/driver/pcap_writer.hpp"

#include <pcap/pcap.h>

namespace uavtrack::driver {

PcapWriter::PcapWriter(const std::string& path) : frame_(65536) {
  pcap_t* p = pcap_open_dead_with_tstamp_precision(DLT_EN10MB, 65535, PCAP_TSTAMP_PRECISION_NANO);
  if (p == nullptr) {
    error_ = path + ": cannot create a pcap handle";
    return;
  }
  pcap_ = p;
  pcap_dumper_t* d = pcap_dump_open(p, path.c_str());
  if (d == nullptr) {
    error_ = path + ": " + pcap_geterr(p);
    return;
  }
  dumper_ = d;
}

PcapWriter::~PcapWriter() {
  if (dumper_ != nullptr) pcap_dump_close(static_cast<pcap_dumper_t*>(dumper_));
  if (pcap_ != nullptr) pcap_close(static_cast<pcap_t*>(pcap_));
}

bool PcapWriter::write(std::int64_t t_ns, const UdpDatagram& d) {
  if (dumper_ == nullptr) return false;
  const std::size_t n = build_udp_frame(frame_, d);
  if (n == 0) return false;
  pcap_pkthdr h{};
  h.ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  h.ts.tv_usec = static_cast<suseconds_t>(t_ns % 1'000'000'000);  // ns with nano precision
  h.caplen = h.len = static_cast<bpf_u_int32>(n);
  pcap_dump(static_cast<u_char*>(dumper_), &h, frame_.data());
  ++records_;
  bytes_ += 16 + n;
  return true;
}

void PcapWriter::flush() {
  if (dumper_ != nullptr) pcap_dump_flush(static_cast<pcap_dumper_t*>(dumper_));
}

}  // namespace uavtrack::driver
