#include "uavtrack/driver/emulator/capture_packet_feed.hpp"

#include <algorithm>

namespace uavtrack::driver::emulator {

CapturePacketFeed::CapturePacketFeed(std::string path, CaptureFilter filter, bool loop)
    : path_(std::move(path)), filter_(filter), loop_(loop),
      source_(std::make_unique<CaptureSource>(path_, filter_)) {
  if (!source_->ok()) error_ = source_->error();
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
      ++sent_;
      return n;
    }
    if (!loop_) break;
    source_ = std::make_unique<CaptureSource>(path_, filter_);
  }
  finished_ = true;
  return 0;
}

}  // namespace uavtrack::driver::emulator
