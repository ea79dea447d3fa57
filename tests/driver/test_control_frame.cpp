#include <array>
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <vector>

#include "test_bytes.hpp"
#include "uavtrack/driver/control_frame.hpp"
#include "uavtrack/driver/crc.hpp"

using namespace uavtrack::driver;
using test::hex;

namespace {

struct Golden {
  const char* name;
  const char* bytes;
  CmdType type;
  std::uint16_t seq;
  std::uint8_t set;
  std::uint8_t id;
  const char* payload;
};

// The frames of the protocol sheet (§2.3, §2.4).
const Golden kGolden[] = {
    {"handshake seq 0",
     "AA 01 19 00 00 00 00 DC 58 00 01 C0 A8 01 32 C1 DA CD D8 C1 DA BA E6 8D F2", CmdType::cmd, 0,
     0x00, 0x01, "C0 A8 01 32 C1 DA CD D8 C1 DA"},
    {"handshake seq 2",
     "AA 01 19 00 00 02 00 6C 6B 00 01 C0 A8 01 32 C1 DA CD D8 C1 DA 6E E9 3B E7", CmdType::cmd, 2,
     0x00, 0x01, "C0 A8 01 32 C1 DA CD D8 C1 DA"},
    {"handshake ACK", "AA 01 10 00 01 00 00 64 53 00 01 00 F1 34 3C 29", CmdType::ack, 0, 0x00,
     0x01, "00"},
    {"heartbeat", "AA 01 0F 00 00 00 00 04 D7 00 03 38 BA 8D 0C", CmdType::cmd, 0, 0x00, 0x03, ""},
    {"start sampling", "AA 01 10 00 00 00 00 B8 09 00 04 01 22 8D 53 07", CmdType::cmd, 0, 0x00,
     0x04, "01"},
    {"dual return", "AA 01 10 00 00 00 00 B8 09 01 06 02 2D D4 AE AD", CmdType::cmd, 0, 0x01, 0x06,
     "02"},
};

// Re-computes both CRCs of a frame whose fields were edited by hand.
void refresh_crcs(std::vector<std::uint8_t>& f) {
  const std::uint16_t c16 = crc16(std::span<const std::uint8_t>(f).first(7));
  f[7] = static_cast<std::uint8_t>(c16);
  f[8] = static_cast<std::uint8_t>(c16 >> 8);
  const std::size_t at = f.size() - 4;
  const std::uint32_t c32 = crc32(std::span<const std::uint8_t>(f).first(at));
  for (std::size_t i = 0; i < 4; ++i) f[at + i] = static_cast<std::uint8_t>(c32 >> (8 * i));
}

}  // namespace

TEST_CASE("golden frames decode field by field and re-encode byte for byte",
          "[driver][control_frame]") {
  for (const Golden& g : kGolden) {
    SECTION(g.name) {
      const auto bytes = hex(g.bytes);
      const auto payload = hex(g.payload);
      const auto frame = decode_control_frame(bytes);
      REQUIRE(frame.has_value());
      CHECK(frame->cmd_type == g.type);
      CHECK(frame->seq == g.seq);
      CHECK(frame->cmd_set == g.set);
      CHECK(frame->cmd_id == g.id);
      CHECK(std::vector<std::uint8_t>(frame->payload.begin(), frame->payload.end()) == payload);

      std::array<std::uint8_t, 64> out{};
      const auto n = encode_control_frame(out, g.type, g.seq, g.set, g.id, payload);
      REQUIRE(n.has_value());
      REQUIRE(*n == bytes.size());
      CHECK(std::vector<std::uint8_t>(out.begin(), out.begin() + *n) == bytes);
    }
  }
}

TEST_CASE("the payload view points into the decoded datagram", "[driver][control_frame]") {
  const auto bytes = hex(kGolden[0].bytes);
  const auto frame = decode_control_frame(bytes);
  REQUIRE(frame);
  CHECK(frame->payload.data() == bytes.data() + 11);
  CHECK(frame->payload.size() == 10);
}

TEST_CASE("frames of maximum length round-trip, longer ones are refused",
          "[driver][control_frame]") {
  std::vector<std::uint8_t> payload(1385);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 7);
  std::vector<std::uint8_t> out(1500);
  const auto n = encode_control_frame(out, CmdType::msg, 0xFFFF, 0x02, 0xFE, payload);
  REQUIRE(n);
  CHECK(*n == 1400);
  const auto frame = decode_control_frame(std::span<const std::uint8_t>(out).first(*n));
  REQUIRE(frame);
  CHECK(frame->cmd_type == CmdType::msg);
  CHECK(frame->seq == 0xFFFF);
  CHECK(frame->cmd_set == 0x02);
  CHECK(frame->cmd_id == 0xFE);
  CHECK(std::equal(payload.begin(), payload.end(), frame->payload.begin(), frame->payload.end()));

  payload.push_back(0);
  CHECK(encode_control_frame(out, CmdType::msg, 0, 0, 0, payload).error() ==
        EncodeError::payload_too_large);
}

TEST_CASE("encoding into a short buffer is refused without writing past it",
          "[driver][control_frame]") {
  std::array<std::uint8_t, 20> out{};
  out.fill(0x5A);
  const auto payload = hex("C0 A8 01 32 C1 DA CD D8 C1 DA");
  const auto n = encode_control_frame(out, CmdType::cmd, 0, 0, 1, payload);  // needs 25 bytes
  CHECK(n.error() == EncodeError::buffer_too_small);
  for (std::uint8_t b : out) CHECK(b == 0x5A);
}

TEST_CASE("truncated frames are rejected at every length", "[driver][control_frame]") {
  const auto bytes = hex(kGolden[0].bytes);
  CHECK(decode_control_frame({}).error() == DecodeError::truncated);
  for (std::size_t n = 1; n < bytes.size(); ++n) {
    CAPTURE(n);
    CHECK(decode_control_frame(std::span<const std::uint8_t>(bytes).first(n)).error() ==
          DecodeError::truncated);
  }
}

TEST_CASE("an oversized datagram is a length mismatch", "[driver][control_frame]") {
  auto bytes = hex(kGolden[3].bytes);
  bytes.push_back(0x00);
  CHECK(decode_control_frame(bytes).error() == DecodeError::length_mismatch);
}

TEST_CASE("wrong sof, version and CRCs are told apart", "[driver][control_frame]") {
  const auto good = hex(kGolden[4].bytes);

  auto sof = good;
  sof[0] = 0x55;
  CHECK(decode_control_frame(sof).error() == DecodeError::bad_sof);

  auto version = good;
  version[1] = 0x02;
  CHECK(decode_control_frame(version).error() == DecodeError::bad_version);
  refresh_crcs(version);  // even with valid CRCs
  CHECK(decode_control_frame(version).error() == DecodeError::bad_version);

  auto header_crc = good;
  header_crc[7] ^= 0x01;
  CHECK(decode_control_frame(header_crc).error() == DecodeError::bad_header_crc);

  auto frame_crc = good;
  frame_crc[15] ^= 0x80;
  CHECK(decode_control_frame(frame_crc).error() == DecodeError::bad_frame_crc);

  auto payload = good;
  payload[11] = 0x00;  // start -> stop without updating the CRC32
  CHECK(decode_control_frame(payload).error() == DecodeError::bad_frame_crc);
}

TEST_CASE("length fields outside 15..1400 are rejected", "[driver][control_frame]") {
  auto f = hex(kGolden[3].bytes);  // heartbeat, 15 bytes
  f[2] = 14;
  refresh_crcs(f);
  CHECK(decode_control_frame(f).error() == DecodeError::length_mismatch);

  std::vector<std::uint8_t> big(1401, 0);
  big[0] = 0xAA;
  big[1] = 0x01;
  big[2] = static_cast<std::uint8_t>(1401 & 0xFF);
  big[3] = static_cast<std::uint8_t>(1401 >> 8);
  refresh_crcs(big);
  CHECK(decode_control_frame(big).error() == DecodeError::length_mismatch);
}

TEST_CASE("an unknown cmd_type is rejected after the CRCs check", "[driver][control_frame]") {
  auto f = hex(kGolden[3].bytes);
  f[4] = 3;
  refresh_crcs(f);
  CHECK(decode_control_frame(f).error() == DecodeError::unknown_type);
  f[4] = 2;
  refresh_crcs(f);
  CHECK(decode_control_frame(f)->cmd_type == CmdType::msg);
}

TEST_CASE("every single-byte corruption of a frame is rejected", "[driver][control_frame]") {
  for (const Golden& g : kGolden) {
    const auto good = hex(g.bytes);
    for (std::size_t i = 0; i < good.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        auto bad = good;
        bad[i] ^= static_cast<std::uint8_t>(1U << bit);
        CAPTURE(g.name, i, bit);
        CHECK_FALSE(decode_control_frame(bad).has_value());
      }
    }
  }
}

TEST_CASE("random garbage is rejected, never read past", "[driver][control_frame]") {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> size(0, 1500);
  int accepted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // An exact-size heap buffer, so that ASan catches any read past its end.
    std::vector<std::uint8_t> buf(size(rng));
    for (auto& b : buf) b = static_cast<std::uint8_t>(byte(rng));
    if (trial % 2 == 0 && buf.size() >= 2) {  // half of them get past the first checks
      buf[0] = 0xAA;
      buf[1] = 0x01;
    }
    if (decode_control_frame(buf)) ++accepted;
  }
  CHECK(accepted == 0);
}
