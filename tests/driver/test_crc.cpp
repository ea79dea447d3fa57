#include "uavtrack/driver/crc.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <string_view>

#include "test_bytes.hpp"

using namespace uavtrack::driver;
using test::hex;

namespace {
std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}
}  // namespace

TEST_CASE("CRC check values for \"123456789\"", "[driver][crc]") {
  CHECK(crc16(bytes_of("123456789")) == 0xAB4E);
  CHECK(crc32(bytes_of("123456789")) == 0xB08DB5B1U);
}

TEST_CASE("CRCs of no bytes are the seeds as the protocol states them", "[driver][crc]") {
  CHECK(crc16({}) == 0x4C49);       // register starts at the seed, no final XOR
  CHECK(crc32({}) == 0x564F580AU);  // zlib.crc32(b"", 0x564F580A)
}

TEST_CASE("CRCs of the worked handshake frame", "[driver][crc]") {
  const auto frame =
      hex("AA 01 19 00 00 00 00 DC 58 00 01 C0 A8 01 32 C1 DA CD D8 C1 DA BA E6 8D F2");
  const std::span<const std::uint8_t> all(frame);
  CHECK(crc16(all.first(7)) == 0x58DC);
  CHECK(crc16(all.first(9)) == 0);  // header including its CRC checks to zero
  CHECK(crc32(all.first(21)) == 0xF28DE6BAU);
}

TEST_CASE("CRC16 over a checked header is zero for other frames too", "[driver][crc]") {
  for (const char* text : {"AA 01 10 00 01 00 00 64 53", "AA 01 0F 00 00 00 00 04 D7",
                           "AA 01 19 00 00 02 00 6C 6B", "AA 01 10 00 00 00 00 B8 09"}) {
    CHECK(crc16(hex(text)) == 0);
  }
}
