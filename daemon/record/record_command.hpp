#pragma once
// Registers `uavtrack record --out FILE.pcap`: the datagrams the session receives from the device,
// into pcap (libpcap's dump API, no capture privileges), with rotation by size or time.

#include <CLI/CLI.hpp>

namespace uavtrack::live {

void add_record_command(CLI::App& app);

}  // namespace uavtrack::live
