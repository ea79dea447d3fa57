#pragma once
// The functions of libpcap that the captures use, from the library opened on first use.

#include <pcap/pcap.h>

#include <string>

namespace uavtrack::driver {

struct LibPcapFunctions {
  decltype(&::pcap_fopen_offline_with_tstamp_precision) fopen_offline_with_tstamp_precision;
  decltype(&::pcap_open_dead_with_tstamp_precision) open_dead_with_tstamp_precision;
  decltype(&::pcap_datalink) datalink;
  decltype(&::pcap_major_version) major_version;
  decltype(&::pcap_file) file;
  decltype(&::pcap_next_ex) next_ex;
  decltype(&::pcap_geterr) geterr;
  decltype(&::pcap_close) close;
  decltype(&::pcap_dump_fopen) dump_fopen;
  decltype(&::pcap_dump) dump;
  decltype(&::pcap_dump_flush) dump_flush;
  decltype(&::pcap_dump_close) dump_close;
  std::string error;  // empty when libpcap and every function above were found
};

// libpcap, opened the first time a capture is read or written (thread-safe); nothing else of the
// process needs it.
const LibPcapFunctions& libpcap();

}  // namespace uavtrack::driver
