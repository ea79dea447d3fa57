#include <signal.h>
#include <sys/resource.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <vector>

#include "temp_dir.hpp"
#include "uavtrack/driver/pcap_reader.hpp"
#include "uavtrack/driver/pcap_writer.hpp"
#include "uavtrack/driver/rotating_pcap_writer.hpp"

using namespace uavtrack::driver;

namespace {
std::vector<char> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void write_all(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void put32(std::vector<char>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// A little-endian pcapng: section header, one Ethernet interface whose time unit is one second
// (if_tsresol = 10^0), then one 60-byte enhanced packet block per entry of seconds.
std::vector<char> pcapng_in_seconds(const std::vector<std::uint64_t>& seconds) {
  std::vector<char> b;
  for (std::uint32_t v : {0x0A0D0D0Au, 28u, 0x1A2B3C4Du, 1u, 0xFFFFFFFFu, 0xFFFFFFFFu, 28u})
    put32(b, v);  // version 1.0, section length unknown
  for (std::uint32_t v : {1u, 32u, 1u, 65535u, 0x00010009u, 0u, 0u, 32u})
    put32(b, v);  // link type 1, snap length, option 9 of length 1 holding 0, end of options
  for (const std::uint64_t t : seconds) {
    for (std::uint32_t v : {6u, 92u, 0u, static_cast<std::uint32_t>(t >> 32),
                            static_cast<std::uint32_t>(t), 60u, 60u})
      put32(b, v);
    b.insert(b.end(), 60, '\0');
    put32(b, 92u);
  }
  return b;
}

// Writes n datagrams of 100 bytes, 400 us apart.
void write_capture(const std::string& path, int n) {
  PcapWriter w(path);
  REQUIRE(w.ok());
  std::vector<std::uint8_t> payload(100);
  for (int i = 0; i < n; ++i) {
    payload[0] = static_cast<std::uint8_t>(i);
    REQUIRE(w.write(1'700'000'000'000'000'123LL + i * 400'000LL,
                    {0x7F000002, 0x7F000001, 60001, 56001, payload}));
  }
  CHECK(w.records() == static_cast<std::uint64_t>(n));
}
}  // namespace

TEST_CASE("records written with the dump API read back with nanosecond times") {
  TempDir dir("pcap-rw");
  const std::string path = dir.file("a.pcap");
  write_capture(path, 5);
  PcapReader r(path);
  REQUIRE(r.ok());
  CHECK(r.link_type() == 1);
  PcapRecord rec;
  for (int i = 0; i < 5; ++i) {
    REQUIRE(r.next(rec) == PcapReader::Next::record);
    CHECK(rec.index == static_cast<std::uint64_t>(i + 1));
    CHECK(rec.t_ns == 1'700'000'000'000'000'123LL + i * 400'000LL);
    CHECK(rec.bytes.size() == 142);  // 14 + 20 + 8 + 100
    CHECK(rec.bytes[42] == i);
  }
  CHECK(r.next(rec) == PcapReader::Next::end);
  CHECK(r.records() == 5);
}

TEST_CASE("bad captures: a clear error naming the file and where, records before it kept") {
  TempDir dir("pcap-bad");
  SECTION("missing file") {
    PcapReader r(dir.file("missing.pcap"));
    CHECK_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("missing.pcap"));
  }
  SECTION("empty file") {
    write_all(dir.file("empty.pcap"), {});
    PcapReader r(dir.file("empty.pcap"));
    CHECK_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("empty.pcap") && Catch::Contains("empty"));
  }
  SECTION("not a capture") {
    const std::string text = "t x y z qx qy qz qw\n1 2 3 4 5 6 7 8\n";
    write_all(dir.file("text.pcap"), {text.begin(), text.end()});
    PcapReader r(dir.file("text.pcap"));
    CHECK_FALSE(r.ok());
    CHECK_THAT(r.error(), Catch::Contains("text.pcap") && Catch::Contains("not a readable"));
  }
  SECTION("truncated in the middle of a record") {
    const std::string path = dir.file("cut.pcap");
    write_capture(path, 4);
    auto bytes = read_all(path);
    bytes.resize(24 + 3 * (16 + 142) + 50);  // three whole records and part of the fourth
    write_all(path, bytes);
    PcapReader r(path);
    REQUIRE(r.ok());
    PcapRecord rec;
    for (int i = 0; i < 3; ++i) CHECK(r.next(rec) == PcapReader::Next::record);
    CHECK(r.next(rec) == PcapReader::Next::error);
    CHECK_THAT(r.error(), Catch::Contains("cut.pcap") && Catch::Contains("record 4") &&
                              Catch::Contains("offset 498"));
  }
  SECTION("a capture time beyond int64 nanoseconds") {
    const std::string path = dir.file("far.pcapng");
    write_all(path, pcapng_in_seconds({1'700'000'000, 10'000'000'000}));
    PcapReader r(path);
    REQUIRE(r.ok());
    PcapRecord rec;
    REQUIRE(r.next(rec) == PcapReader::Next::record);
    CHECK(rec.t_ns == 1'700'000'000'000'000'000LL);
    CHECK(r.next(rec) == PcapReader::Next::error);
    CHECK_THAT(r.error(), Catch::Contains("far.pcapng") && Catch::Contains("record 2") &&
                              Catch::Contains("out of range"));
    CHECK(r.records() == 1);
  }
  SECTION("corrupt record header") {
    const std::string path = dir.file("corrupt.pcap");
    write_capture(path, 3);
    auto bytes = read_all(path);
    const std::size_t second = 24 + 16 + 142;  // record 2's header: caplen at +8
    bytes[second + 8] = '\xff';
    bytes[second + 9] = '\xff';
    bytes[second + 10] = '\xff';
    bytes[second + 11] = '\x7f';
    write_all(path, bytes);
    PcapReader r(path);
    REQUIRE(r.ok());
    PcapRecord rec;
    CHECK(r.next(rec) == PcapReader::Next::record);
    CHECK(r.next(rec) == PcapReader::Next::error);
    CHECK_THAT(r.error(), Catch::Contains("record 2"));
  }
}

TEST_CASE("the writer reports a path it cannot create") {
  PcapWriter w("/nonexistent-folder/x.pcap");
  CHECK_FALSE(w.ok());
  CHECK_THAT(w.error(), Catch::Contains("x.pcap"));
}

TEST_CASE("rotation starts a new numbered file by size and by age") {
  TempDir dir("pcap-rotate");
  std::vector<std::uint8_t> payload(1000);
  const UdpDatagram d{0x7F000002, 0x7F000001, 60001, 56001, payload};
  {
    RotatingPcapWriter w(dir.file("size.pcap"), {3 * (16 + 1042) + 24, 0});  // 3 records a file
    REQUIRE(w.ok());
    for (int i = 0; i < 7; ++i) REQUIRE(w.write(i * 1000, d));
    CHECK(w.files() == 3);
    CHECK(w.current_path() == dir.file("size-0002.pcap"));
  }
  for (const char* f : {"size-0000.pcap", "size-0001.pcap", "size-0002.pcap"}) {
    PcapReader r(dir.file(f));
    REQUIRE(r.ok());
    PcapRecord rec;
    int n = 0;
    while (r.next(rec) == PcapReader::Next::record) ++n;
    CHECK(n == (std::string(f) == "size-0002.pcap" ? 1 : 3));
  }
  RotatingPcapWriter by_age(dir.file("age.pcap"), {0, 1'000'000'000});
  for (int i = 0; i < 5; ++i)
    REQUIRE(by_age.write(i * 600'000'000LL, d));  // 0, 0.6 | 1.2, 1.8 | 2.4
  CHECK(by_age.files() == 3);
  RotatingPcapWriter plain(dir.file("plain.pcap"), {});
  REQUIRE(plain.write(0, d));
  CHECK(plain.current_path() == dir.file("plain.pcap"));
}

TEST_CASE("a failed write ends the file at its last whole record, readable, and says so") {
  TempDir dir("pcap-full");
  const std::string path = dir.file("full.pcap");
  std::vector<std::uint8_t> payload(1000);  // records of 16 + 1042 bytes
  const UdpDatagram d{0x7F000002, 0x7F000001, 60001, 56001, payload};
  // A file size limit stands in for a full disk: writes beyond it fail (EFBIG) part way.
  struct sigaction ignore = {}, old_action = {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGXFSZ, &ignore, &old_action);
  rlimit old_limit = {};
  getrlimit(RLIMIT_FSIZE, &old_limit);
  rlimit limit = old_limit;
  limit.rlim_cur = 50'000;
  int accepted = 0;
  bool refused = false;
  {
    REQUIRE(setrlimit(RLIMIT_FSIZE, &limit) == 0);
    PcapWriter w(path);
    REQUIRE(w.ok());
    for (int i = 0; i < 200 && !refused; ++i) {
      payload[0] = static_cast<std::uint8_t>(i);
      if (w.write(1'700'000'000'000'000'000LL + i * 400'000LL, d)) {
        ++accepted;
      } else {
        refused = true;
      }
    }
    setrlimit(RLIMIT_FSIZE, &old_limit);
    sigaction(SIGXFSZ, &old_action, nullptr);
    REQUIRE(refused);
    CHECK(w.failed());
    CHECK_FALSE(w.ok());
    CHECK_FALSE(w.write(0, d));
    CHECK_FALSE(w.close());
    CHECK_THAT(w.error(), Catch::Contains("full.pcap") && Catch::Contains("File too large") &&
                              Catch::Contains("keeps the 47 whole records"));
    CHECK(w.records() == 47);                          // 24 + 47 * 1058 bytes fit in 50,000
    CHECK(static_cast<int>(w.records()) <= accepted);  // none that was refused
  }
  CHECK(std::filesystem::file_size(path) == 24 + 47 * 1058);
  PcapReader r(path);
  REQUIRE(r.ok());
  PcapRecord rec;
  int n = 0;
  while (r.next(rec) == PcapReader::Next::record) {
    CHECK(rec.bytes[42] == n);
    ++n;
  }
  CHECK(r.error().empty());
  CHECK(n == 47);
}

TEST_CASE("the rotating writer stops at a failed write and counts what the files keep") {
  RotatingPcapWriter w("/dev/full", {});
  std::vector<std::uint8_t> payload(1000);
  const UdpDatagram d{0x7F000002, 0x7F000001, 60001, 56001, payload};
  bool refused = false;
  for (int i = 0; i < 100 && !refused; ++i) refused = !w.write(i, d);
  CHECK(refused);
  CHECK_FALSE(w.ok());
  CHECK_THAT(w.error(), Catch::Contains("No space left on device"));
  CHECK(w.records() == 0);
  CHECK_FALSE(w.close());
}
