#pragma once
// One source of recorded data, whatever the container: a pcap/pcapng capture, a ROS 1 bag or a
// Livox Viewer .lvx file, told apart by content. A source hands out, in recording order, either
// Livox SDK data packets (pcap, .lvx: they go through the same decoder as live datagrams) or
// points already converted, with their per-point sensor times (bags: they go straight to scan
// assembly). Replay, detect and eval read every recording through this interface.

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/capture_source.hpp"
#include "uavtrack/recording/recording_kind.hpp"

namespace uavtrack::recording {

struct RecordedItem {
  enum class Kind : std::uint8_t { datagram, points };
  Kind kind = Kind::datagram;
  // The recording's own clock (pcap capture time, bag receive time, .lvx frame time): pacing and
  // the recording's length; never used by the tracker.
  std::int64_t record_ns = 0;
  std::span<const std::uint8_t> datagram;  // kind datagram: one SDK data packet
  std::span<const core::Point> points;     // kind points: points with sensor times
};

struct RecordingOptions {
  driver::CaptureFilter filter;  // pcap: the data port and source IP
  std::string topic;             // bag: the LiDAR topic (empty: the only one there is)
};

class RecordedSource {
 public:
  virtual ~RecordedSource() = default;
  virtual RecordingKind kind() const = 0;
  // The next item; false at the end, or at damage (error() then names the file and the place).
  virtual bool next(RecordedItem& item) = 0;
  virtual const std::string& error() const = 0;
  virtual double progress() const = 0;  // share of the file read, 0..1
  // What was read and what was skipped, as summary lines ("name      text\n").
  virtual std::string describe() const = 0;
  // A capture's counters (pcap sources only).
  virtual const driver::CaptureCounters* capture_counters() const { return nullptr; }
};

struct OpenedRecording {
  std::unique_ptr<RecordedSource> source;  // null when it cannot be opened
  std::string error;
  // The file's content is at fault (not a recording, a bad message definition, no LiDAR topic):
  // exit code 3 as for damage; false: the file cannot be opened at all (exit code 2).
  bool bad_recording = false;
};

OpenedRecording open_recording(const std::string& path, const RecordingOptions& options);

}  // namespace uavtrack::recording
