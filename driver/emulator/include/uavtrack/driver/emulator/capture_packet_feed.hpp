#pragma once
// A PacketFeed that sends the point packets of a capture, in order, as the emulator asks for them
// (IMU packets of the capture are left out: the emulator makes its own at its rate).

#include <string>

#include "uavtrack/driver/capture_source.hpp"
#include "uavtrack/driver/emulator/packet_feed.hpp"

namespace uavtrack::driver::emulator {

class CapturePacketFeed final : public PacketFeed {
 public:
  // Opening errors: ok() false and error() says why. loop: start again at the end.
  CapturePacketFeed(std::string path, CaptureFilter filter, bool loop = false);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::size_t next_packet(const PacketRequest& request, std::span<std::uint8_t> out) override;
  std::uint64_t sent() const { return sent_; }
  bool finished() const { return finished_; }

 private:
  std::string path_;
  CaptureFilter filter_;
  bool loop_;
  std::unique_ptr<CaptureSource> source_;
  std::string error_;
  std::uint64_t sent_ = 0;
  bool finished_ = false;
};

}  // namespace uavtrack::driver::emulator
