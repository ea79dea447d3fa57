#include <memory>

#include "uavtrack/recording/bag_recording.hpp"
#include "uavtrack/recording/lvx_recording.hpp"
#include "uavtrack/recording/pcap_recording.hpp"
#include "uavtrack/recording/recorded_source.hpp"

namespace uavtrack::recording {

OpenedRecording open_recording(const std::string& path, const RecordingOptions& options) {
  OpenedRecording out;
  const SniffedKind k = sniff_kind(path);
  if (!k.error.empty()) {
    out.error = k.error;
    return out;
  }
  switch (k.kind) {
    case RecordingKind::pcap:
    case RecordingKind::pcapng: {
      auto s = std::make_unique<PcapRecording>(path, options.filter, k.kind);
      if (!s->ok()) {
        out.error = s->error();
        out.bad_recording = true;
        return out;
      }
      out.source = std::move(s);
      return out;
    }
    case RecordingKind::ros1_bag: {
      auto s = std::make_unique<BagRecording>(path, options.topic);
      if (!s->ok()) {
        out.error = s->error();
        out.bad_recording = !s->cannot_open() && !s->topic_is_usage_error();
        return out;
      }
      out.source = std::move(s);
      return out;
    }
    case RecordingKind::lvx: {
      auto s = std::make_unique<LvxRecording>(path);
      if (!s->ok()) {
        out.error = s->error();
        out.bad_recording = !s->cannot_open();
        return out;
      }
      out.source = std::move(s);
      return out;
    }
    case RecordingKind::unknown:
      break;
  }
  out.error = path + ": byte 0: not a recording this program reads (expected the magic of a " +
              "pcap or pcapng capture, a ROS 1 bag '#ROSBAG V2.0' or a Livox Viewer .lvx " +
              "'livox_tech')";
  out.bad_recording = true;
  return out;
}

}  // namespace uavtrack::recording
