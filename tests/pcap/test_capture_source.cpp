#include <catch2/catch.hpp>
#include <fstream>
#include <vector>

#include "temp_dir.hpp"
#include "uavtrack/driver/capture_source.hpp"
#include "uavtrack/driver/pcap_writer.hpp"

using namespace uavtrack::driver;

TEST_CASE("the source keeps datagrams to the data port from the chosen device, counts the rest") {
  TempDir dir("capture-source");
  const std::string path = dir.file("mixed.pcap");
  {
    PcapWriter w(path);
    REQUIRE(w.ok());
    std::vector<std::uint8_t> payload(20, 7);
    w.write(1000, {0x7F000002, 0x7F000001, 60001, 56001, payload});  // data from the device
    w.write(2000, {0x7F000002, 0x7F000001, 65000, 55501, payload});  // a control frame
    w.write(3000, {0x7F000003, 0x7F000001, 60001, 56001, payload});  // data from another device
    w.write(4000, {0x7F000002, 0x7F000001, 60001, 56001, payload});
  }
  CaptureFilter f;
  f.source_ip = parse_ipv4_host_order("127.0.0.2");
  CaptureSource src(path, f);
  REQUIRE(src.ok());
  CapturedDatagram d;
  REQUIRE(src.next(d));
  CHECK(d.capture_ns == 1000);
  CHECK(d.record == 1);
  REQUIRE(src.next(d));
  CHECK(d.record == 4);
  CHECK_FALSE(src.next(d));
  CHECK(src.error().empty());
  CHECK(src.counters().records == 4);
  CHECK(src.counters().datagrams == 2);
  CHECK(src.counters().other_port == 1);
  CHECK(src.counters().other_source == 1);
  CHECK(src.progress() == Approx(1.0));
}

TEST_CASE("an unsupported link type is refused with the file and the type") {
  TempDir dir("capture-link");
  const std::string path = dir.file("usb.pcap");
  // A classic pcap header (microseconds, v2.4, snaplen 65535) with link type 189 (USB).
  const unsigned char header[24] = {0xd4, 0xc3, 0xb2, 0xa1, 2,    0,    4, 0, 0,   0, 0, 0,
                                    0,    0,    0,    0,    0xff, 0xff, 0, 0, 189, 0, 0, 0};
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(header), 24);
  CaptureSource src(path, {});
  CHECK_FALSE(src.ok());
  CHECK_THAT(src.error(), Catch::Contains("usb.pcap") && Catch::Contains("link type 189"));
}

TEST_CASE("parse_ipv4") {
  CHECK(parse_ipv4_host_order("127.0.0.1") == 0x7F000001u);
  CHECK_FALSE(parse_ipv4_host_order("127.0.0"));
  CHECK_FALSE(parse_ipv4_host_order("localhost"));
}
