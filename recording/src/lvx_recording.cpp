#include "uavtrack/recording/lvx_recording.hpp"

#include <sstream>

namespace uavtrack::recording {

LvxRecording::LvxRecording(const std::string& path) : file_(path), reader_(file_, path) {
  if (!file_.ok()) {
    error_ = file_.error();
    return;
  }
  if (!reader_.open()) {
    error_ = reader_.error();
    return;
  }
  device_ = reader_.header().devices.front().index;
}

bool LvxRecording::next(RecordedItem& item) {
  if (!error_.empty()) return false;
  LvxPackage p;
  for (;;) {
    const LvxReader::Next n = reader_.next(p);
    if (n == LvxReader::Next::end) return false;
    if (n == LvxReader::Next::error) {
      error_ = reader_.error();
      return false;
    }
    if (p.device != device_) {
      ++other_device_;
      continue;
    }
    ++used_;
    item.kind = RecordedItem::Kind::datagram;
    // The file keeps no capture time: frames follow each other at the frame duration.
    item.record_ns = static_cast<std::int64_t>(p.frame_index) *
                     static_cast<std::int64_t>(reader_.header().frame_duration_ms) * 1'000'000;
    item.datagram = p.packet;
    item.points = {};
    return true;
  }
}

std::string LvxRecording::describe() const {
  std::ostringstream o;
  const auto& h = reader_.header();
  const auto& c = reader_.counters();
  o << "lvx       version " << int{h.version[0]} << "." << int{h.version[1]} << "."
    << int{h.version[2]} << "." << int{h.version[3]} << ", " << h.frame_duration_ms
    << " ms frames: " << c.frames << " frames, " << c.packages << " packages; " << used_
    << " of device " << int{device_};
  if (!h.devices.empty())
    o << " (" << device_type_name(h.devices.front().type) << " " << h.devices.front().lidar_code
      << ")";
  if (other_device_ > 0) o << ", " << other_device_ << " of other devices skipped";
  o << "\n";
  return o.str();
}

}  // namespace uavtrack::recording
