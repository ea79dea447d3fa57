#include "libpcap_functions.hpp"

#include "uavtrack/driver/on_demand_library.hpp"

namespace uavtrack::driver {

const LibPcapFunctions& libpcap() {
  static const LibPcapFunctions functions = [] {
    static OnDemandLibrary lib(UAVTRACK_LIBPCAP_SONAME, "libpcap0.8");
    LibPcapFunctions f{};
    lib.bind(f.fopen_offline_with_tstamp_precision, "pcap_fopen_offline_with_tstamp_precision");
    lib.bind(f.open_dead_with_tstamp_precision, "pcap_open_dead_with_tstamp_precision");
    lib.bind(f.datalink, "pcap_datalink");
    lib.bind(f.major_version, "pcap_major_version");
    lib.bind(f.file, "pcap_file");
    lib.bind(f.next_ex, "pcap_next_ex");
    lib.bind(f.geterr, "pcap_geterr");
    lib.bind(f.close, "pcap_close");
    lib.bind(f.dump_fopen, "pcap_dump_fopen");
    lib.bind(f.dump, "pcap_dump");
    lib.bind(f.dump_flush, "pcap_dump_flush");
    lib.bind(f.dump_close, "pcap_dump_close");
    f.error = lib.error();
    return f;
  }();
  return functions;
}

}  // namespace uavtrack::driver
