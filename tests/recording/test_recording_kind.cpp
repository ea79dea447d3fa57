#include <catch2/catch.hpp>
#include <fstream>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "uavtrack/recording/recording_kind.hpp"

using namespace uavtrack::recording;

namespace {
RecordingKind of(const std::string& bytes) {
  return kind_of(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                               bytes.size()));
}
}  // namespace

TEST_CASE("a recording's kind comes from its first bytes") {
  CHECK(of(std::string("\xd4\xc3\xb2\xa1\x02\x00\x04\x00", 8)) == RecordingKind::pcap);  // us, LE
  CHECK(of(std::string("\x4d\x3c\xb2\xa1", 4)) == RecordingKind::pcap);  // ns, little-endian
  CHECK(of(std::string("\xa1\xb2\xc3\xd4", 4)) == RecordingKind::pcap);  // big-endian
  CHECK(of(std::string("\x0a\x0d\x0d\x0a\x1c\x00\x00\x00", 8)) == RecordingKind::pcapng);
  CHECK(of("#ROSBAG V2.0\nE\0\0\0") == RecordingKind::ros1_bag);
  CHECK(of(std::string("livox_tech\0\0\0\0\0\0\1\1\0\0", 20)) == RecordingKind::lvx);
  CHECK(of("#ROSBAG V1.2\n") == RecordingKind::unknown);  // the older bag format
  CHECK(of("livox_tech") == RecordingKind::unknown);      // too short for the signature
  CHECK(of("") == RecordingKind::unknown);
}

TEST_CASE("the file name does not decide the kind") {
  TempDir dir("kind");
  std::ofstream(dir.file("looks.pcap"), std::ios::binary) << "#ROSBAG V2.0\n";
  CHECK(sniff_kind(dir.file("looks.pcap")).kind == RecordingKind::ros1_bag);
  const SniffedKind missing = sniff_kind(dir.file("none.bag"));
  CHECK(missing.kind == RecordingKind::unknown);
  CHECK_THAT(missing.error, Catch::Contains("none.bag") && Catch::Contains("cannot be opened"));
}
