#pragma once
// A PacketFeed that sends the point packets of a capture, in order, as the emulator asks for them
// (IMU packets of the capture are left out: the emulator makes its own at its rate). Looping, each
// pass is shifted in time so that the device clock keeps counting.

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
  void shift_time(const PacketHeader& header, std::span<std::uint8_t> packet);
  static constexpr std::int64_t kLoopGapNs = 400'000;  // one Horizon packet

  std::string path_;
  std::int64_t offset_ns_ = 0;  // added to the capture's times, one capture span per pass
  std::int64_t first_ns_ = 0, last_ns_ = 0;
  bool have_first_ = false;
  CaptureFilter filter_;
  bool loop_;
  std::unique_ptr<CaptureSource> source_;
  std::string error_;
  std::uint64_t sent_ = 0;
  bool finished_ = false;
};

}  // namespace uavtrack::driver::emulator
