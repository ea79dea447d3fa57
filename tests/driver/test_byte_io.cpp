#include "uavtrack/driver/byte_io.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cstdint>

using namespace uavtrack::driver;

TEST_CASE("little-endian loads at unaligned offsets", "[driver][byte_io]") {
  const std::array<std::uint8_t, 9> b{0xFF, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x88};
  CHECK(load_le<std::uint16_t>(b.data() + 1) == 0x0201);
  CHECK(load_le<std::uint32_t>(b.data() + 1) == 0x04030201U);
  CHECK(load_le<std::uint64_t>(b.data() + 1) == 0x8807060504030201ULL);
  CHECK(load_le<std::int32_t>(b.data() + 5) == static_cast<std::int32_t>(0x88070605U));
  CHECK(load_le<std::int8_t>(b.data() + 8) == -120);
}

TEST_CASE("little-endian stores round-trip, floats as IEEE-754 bits", "[driver][byte_io]") {
  std::array<std::uint8_t, 13> b{};
  store_le<std::int32_t>(b.data() + 1, -2);
  CHECK(b[1] == 0xFE);
  CHECK(b[2] == 0xFF);
  CHECK(b[4] == 0xFF);
  store_le<float>(b.data() + 5, 1.0F);  // 0x3F800000
  CHECK(b[5] == 0x00);
  CHECK(b[6] == 0x00);
  CHECK(b[7] == 0x80);
  CHECK(b[8] == 0x3F);
  CHECK(load_le<float>(b.data() + 5) == 1.0F);
  store_le<std::uint32_t>(b.data() + 9, 0xDEADBEEFU);
  CHECK(load_le<std::uint32_t>(b.data() + 9) == 0xDEADBEEFU);
  CHECK(load_le<std::int32_t>(b.data() + 1) == -2);
}

TEST_CASE("ByteReader never reads past its span", "[driver][byte_io]") {
  const std::array<std::uint8_t, 3> b{0x34, 0x12, 0x56};
  ByteReader r(b);
  CHECK(r.get<std::uint16_t>() == 0x1234);
  CHECK(r.remaining() == 1);
  CHECK(r.get<std::uint16_t>() == 0);  // only one byte left
  CHECK_FALSE(r.ok());
  CHECK(r.get<std::uint8_t>() == 0);  // stays failed
  CHECK_FALSE(r.ok());
}

TEST_CASE("ByteWriter never writes past its span", "[driver][byte_io]") {
  std::array<std::uint8_t, 4> b{};
  ByteWriter w(std::span<std::uint8_t>(b).first(3));
  w.put<std::uint16_t>(0xBEEF);
  CHECK(w.ok());
  w.put<std::uint16_t>(0x1234);
  CHECK_FALSE(w.ok());
  CHECK(w.written() == 2);
  CHECK(b == std::array<std::uint8_t, 4>{0xEF, 0xBE, 0x00, 0x00});
}
