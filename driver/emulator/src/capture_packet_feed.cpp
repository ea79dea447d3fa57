#include "uavtrack/driver/emulator/capture_packet_feed.hpp"

#include <algorithm>

namespace uavtrack::driver::emulator {

CapturePacketFeed::CapturePacketFeed(std::string path, CaptureFilter filter, bool loop)
    : path_(std::move(path)),
      filter_(filter),
      loop_(loop),
      source_(std::make_unique<CaptureSource>(path_, filter_)) {
  if (!source_->ok()) error_ = source_->error();
}

void CapturePacketFeed::shift_time(const PacketHeader& header, std::span<std::uint8_t> packet) {
  // Counting clocks only (no sync, PTP): an 8-byte little-endian ns count at byte 10.
  if (header.timestamp_type != TimestampType::none && header.timestamp_type != TimestampType::ptp)
    return;
  std::int64_t t = 0;
  for (int i = 7; i >= 0; --i) t = (t << 8) | packet[10 + static_cast<std::size_t>(i)];
  if (!have_first_) {
    first_ns_ = t;
    have_first_ = true;
  }
  last_ns_ = t;
  t += offset_ns_;
  for (std::size_t i = 0; i < 8; ++i) packet[10 + i] = static_cast<std::uint8_t>(t >> (8 * i));
}

std::size_t CapturePacketFeed::next_packet(const PacketRequest&, std::span<std::uint8_t> out) {
  if (!error_.empty() || finished_) return 0;
  CapturedDatagram d;
  for (int attempt = 0; attempt < 2; ++attempt) {
    while (source_->next(d)) {
      const auto header = decode_packet_header(d.udp.payload);
      if (header && header->data_type == DataType::imu) continue;
      const std::size_t n = std::min(out.size(), d.udp.payload.size());
      std::copy_n(d.udp.payload.begin(), n, out.begin());
      if (header) shift_time(*header, out.first(n));
      ++sent_;
      return n;
    }
    if (!loop_) break;
    // Each pass continues the device clock, as a sensor that keeps running would.
    offset_ns_ += last_ns_ - first_ns_ + kLoopGapNs;
    have_first_ = false;
    source_ = std::make_unique<CaptureSource>(path_, filter_);
  }
  finished_ = true;
  return 0;
}

}  // namespace uavtrack::driver::emulator
