#pragma once
// Where the emulator's data packets come from.
//
// PacketFeed is the extension point: the emulator asks it for the next point packet whenever
// one is due, at the device's real rate. A recording (pcap replay) implements it by returning
// the recorded datagrams; PointPacketFeed implements it by encoding points from a PointFeed
// with the driver's codec, so that everything downstream exercises the real decoder.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <span>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/data_packet.hpp"

namespace uavtrack::driver::emulator {

// The packet the emulator is about to send.
struct PacketRequest {
  DataType data_type = DataType::extended_cartesian;  // from the coordinate and return modes
  TimestampType timestamp_type = TimestampType::none;
  core::TimeNs time_ns = 0;  // sensor time of the packet's first record
  std::uint32_t status_word = 0;
};

class PacketFeed {
 public:
  virtual ~PacketFeed() = default;
  // Writes the next point packet into `out` (kMaxDataPacketSize bytes) and returns its size;
  // 0 sends nothing this time (a gap, or the end of a recording). Called on the emulator's
  // thread only.
  virtual std::size_t next_packet(const PacketRequest& request, std::span<std::uint8_t> out) = 0;
};

// The records one packet needs.
struct PointRequest {
  core::TimeNs time_ns = 0;             // time of the first record
  std::int64_t record_interval_ns = 0;  // time from one record to the next
  std::size_t records = 0;
  std::size_t returns_per_record = 1;  // returns of record i are out[i*returns .. +returns)
};

class PointFeed {
 public:
  virtual ~PointFeed() = default;
  // Fills out (records * returns_per_record points, all (0, 0, 0) on entry: no return).
  // Coordinates in metres, sensor frame; point times are ignored (the packet carries the time).
  virtual void fill(const PointRequest& request, std::span<core::Point> out) = 0;
};

// Encodes the points of a PointFeed as packets of the requested data type.
class PointPacketFeed final : public PacketFeed {
 public:
  explicit PointPacketFeed(std::shared_ptr<PointFeed> points) : points_(std::move(points)) {}
  std::size_t next_packet(const PacketRequest& request, std::span<std::uint8_t> out) override;

 private:
  std::shared_ptr<PointFeed> points_;
};

// Points handed over by code, sent in order as packets come due; when none are waiting the
// packets carry no returns (a real device streams full packets either way). Thread-safe.
class QueuedPointFeed final : public PointFeed {
 public:
  void push(std::span<const core::Point> points);
  void fill(const PointRequest& request, std::span<core::Point> out) override;
  [[nodiscard]] std::size_t waiting() const;  // points not sent yet

 private:
  mutable std::mutex mutex_;
  std::deque<core::Point> queue_;
};

}  // namespace uavtrack::driver::emulator
