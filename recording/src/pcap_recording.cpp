#include "uavtrack/recording/pcap_recording.hpp"

#include <sstream>

namespace uavtrack::recording {

PcapRecording::PcapRecording(const std::string& path, const driver::CaptureFilter& filter,
                             RecordingKind kind)
    : source_(path, filter), filter_(filter), kind_(kind) {}

bool PcapRecording::next(RecordedItem& item) {
  if (!source_.next(d_)) return false;
  item.kind = RecordedItem::Kind::datagram;
  item.record_ns = d_.capture_ns;
  item.datagram = d_.udp.payload;
  item.points = {};
  return true;
}

std::string PcapRecording::describe() const {
  std::ostringstream o;
  const auto& c = source_.counters();
  o << "records   " << c.records << " read, " << c.datagrams << " to data port "
    << filter_.data_port;
  std::uint64_t skipped = c.other_port + c.other_source;
  for (auto n : c.skipped_frames) skipped += n;
  o << ", " << skipped << " skipped";
  if (skipped > 0) {
    o << " (";
    bool first = true;
    const auto part = [&](const char* what, std::uint64_t n) {
      if (n == 0) return;
      o << (first ? "" : ", ") << what << " " << n;
      first = false;
    };
    part("other port", c.other_port);
    part("other source", c.other_source);
    for (int i = 0; i < driver::kFrameSkipCount; ++i)
      part(std::string(driver::to_string(static_cast<driver::FrameSkip>(i))).c_str(),
           c.skipped_frames[static_cast<std::size_t>(i)]);
    o << ")";
  }
  o << "\n";
  return o.str();
}

}  // namespace uavtrack::recording
