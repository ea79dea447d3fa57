#pragma once
// What a recording is, told by its first bytes (never by its file name).

#include <cstdint>
#include <span>
#include <string>

namespace uavtrack::recording {

enum class RecordingKind { unknown, pcap, pcapng, ros1_bag, lvx };

const char* to_string(RecordingKind k);
// The kind whose magic `head` starts with (the first 24 bytes are enough).
RecordingKind kind_of(std::span<const std::uint8_t> head);

struct SniffedKind {
  RecordingKind kind = RecordingKind::unknown;
  std::string error;  // the file cannot be read; empty otherwise
};
// Reads the first bytes of path.
SniffedKind sniff_kind(const std::string& path);

}  // namespace uavtrack::recording
