#pragma once
// Writes a synthetic stream as a capture in the Horizon's wire format (data packets encoded by
// driver/'s encoder inside Ethernet/IPv4/UDP frames, one pcap record per datagram), with its ground
// truth as a TUM file, so that replay exercises the real decoder.

#include <cstdint>
#include <string>

#include "synthetic_stream.hpp"
#include "uavtrack/driver/packet_layout.hpp"

namespace uavtrack::capture {

struct SyntheticCaptureSpec {
  synthetic::StreamConfig stream;  // slotted is forced on
  synthetic::Trajectory trajectory;
  double seconds = 2.0;
  driver::DataType data_type = driver::DataType::extended_cartesian;  // Horizon's default
  std::uint32_t device_ip = 0x7F000002;  // 127.0.0.2
  std::uint32_t host_ip = 0x7F000001;    // 127.0.0.1
  std::uint16_t device_port = 60001;
  std::uint16_t data_port = 56001;
  std::int64_t capture_t0_ns = 1'767'225'600'000'000'000;  // host clock of the first record
  double truth_rate_hz = 200.0;
};

struct SyntheticCaptureResult {
  bool ok = false;
  std::string error;
  std::uint64_t packets = 0;
  std::uint64_t truth_lines = 0;
};

SyntheticCaptureResult write_synthetic_capture(const SyntheticCaptureSpec& spec,
                                               const std::string& pcap_path,
                                               const std::string& truth_path);

}  // namespace uavtrack::capture
