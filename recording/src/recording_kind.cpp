#include "uavtrack/recording/recording_kind.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "uavtrack/recording/byte_stream.hpp"

namespace uavtrack::recording {

const char* to_string(RecordingKind k) {
  switch (k) {
    case RecordingKind::pcap:
      return "pcap";
    case RecordingKind::pcapng:
      return "pcapng";
    case RecordingKind::ros1_bag:
      return "ROS 1 bag";
    case RecordingKind::lvx:
      return "Livox Viewer .lvx";
    case RecordingKind::unknown:
      break;
  }
  return "unknown";
}

namespace {
bool starts_with(std::span<const std::uint8_t> head, const char* magic, std::size_t n) {
  return head.size() >= n && std::memcmp(head.data(), magic, n) == 0;
}
}  // namespace

RecordingKind kind_of(std::span<const std::uint8_t> head) {
  // pcap: the magic in either byte order, microsecond or nanosecond timestamps.
  static constexpr std::array<const char*, 4> kPcap{"\xd4\xc3\xb2\xa1", "\xa1\xb2\xc3\xd4",
                                                    "\x4d\x3c\xb2\xa1", "\xa1\xb2\x3c\x4d"};
  for (const char* m : kPcap)
    if (starts_with(head, m, 4)) return RecordingKind::pcap;
  if (starts_with(head, "\x0a\x0d\x0d\x0a", 4)) return RecordingKind::pcapng;  // section header
  if (starts_with(head, "#ROSBAG V2.0\n", 13)) return RecordingKind::ros1_bag;
  // .lvx: a 16-byte signature "livox_tech" padded with zeros.
  if (starts_with(head, "livox_tech\0\0\0\0\0\0", 16)) return RecordingKind::lvx;
  return RecordingKind::unknown;
}

SniffedKind sniff_kind(const std::string& path) {
  SniffedKind s;
  FileByteStream in(path);
  if (!in.ok()) {
    s.error = in.error();
    return s;
  }
  std::array<std::uint8_t, 24> head{};
  const std::size_t n = in.read(head);
  s.kind = kind_of(std::span<const std::uint8_t>(head.data(), n));
  return s;
}

}  // namespace uavtrack::recording
