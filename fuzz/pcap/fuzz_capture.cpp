// libFuzzer target: capture ingestion. Any bytes as a capture file through the capture source
// (libpcap, link layers, IPv4/UDP) and the data-packet decoder: no crash, no read past a buffer.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "datagram_decoder.hpp"
#include "uavtrack/driver/capture_source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/uavtrack-fuzz-capture-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);

  uavtrack::driver::CaptureFilter filter;
  uavtrack::driver::CaptureSource source(path, filter);
  uavtrack::pipeline::DatagramDecoder decoder;
  uavtrack::pipeline::PointBlock block;
  uavtrack::driver::CapturedDatagram d;
  while (source.next(d)) decoder.decode(d.udp.payload, block);
  return 0;
}
