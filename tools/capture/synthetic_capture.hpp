#pragma once
// Writes a synthetic stream as a capture in the Horizon's wire format (data packets encoded by
// driver/'s encoder inside Ethernet/IPv4/UDP frames, one pcap record per datagram), with its ground
// truth as a TUM file, so that replay exercises the real decoder.

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "synthetic_stream.hpp"
#include "uavtrack/driver/packet_layout.hpp"
#include "uavtrack/driver/protocol_constants.hpp"

namespace uavtrack::capture {

struct SyntheticCaptureSpec {
  synthetic::StreamConfig stream;  // slotted is forced on
  synthetic::Trajectory trajectory;
  double seconds = 2.0;
  driver::DataType data_type = driver::DataType::extended_cartesian;  // Horizon's default
  std::uint32_t device_ip = 0x7F000002;                               // 127.0.0.2
  std::uint32_t host_ip = 0x7F000001;                                 // 127.0.0.1
  std::uint16_t device_port = 60001;
  std::uint16_t data_port = driver::protocol::kHostDataPort;
  std::int64_t capture_t0_ns = 1'767'225'600'000'000'000;  // host clock of the first record
  double truth_rate_hz = 200.0;
};

// The synthetic stream as data-packet payloads in sensor-time order (slotted is forced on).
class SyntheticPacketStream {
 public:
  SyntheticPacketStream(synthetic::StreamConfig stream, synthetic::Trajectory trajectory,
                        driver::DataType type = driver::DataType::extended_cartesian);
  // Calls emit(std::span<const std::uint8_t> payload, core::TimeNs last_point_ns) for each packet
  // of the next scan; returns an error text, or "" on success.
  template <typename Emit>
  std::string next_scan(Emit&& emit);
  const synthetic::SyntheticStream& stream() const { return stream_; }

 private:
  std::string encode(std::span<const core::Point> chunk);
  synthetic::SyntheticStream stream_;
  driver::DataType type_;
  std::size_t per_packet_;
  std::array<std::uint8_t, driver::kMaxDataPacketSize> buf_{};
  std::size_t size_ = 0;
};

template <typename Emit>
std::string SyntheticPacketStream::next_scan(Emit&& emit) {
  if (per_packet_ == 0) return "synthetic packets are single-return Cartesian (data types 0, 2)";
  const auto points = stream_.next_scan();
  for (std::size_t i = 0; i + per_packet_ <= points.size(); i += per_packet_) {
    const auto chunk = points.subspan(i, per_packet_);
    if (std::string e = encode(chunk); !e.empty()) return e;
    emit(std::span<const std::uint8_t>(buf_.data(), size_), chunk.back().t_ns);
  }
  return {};
}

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
