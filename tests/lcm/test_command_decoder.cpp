#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <vector>

#include "command_decoder.hpp"

using uavtrack::track_command_t;
using uavtrack::lcm_io::decode_command;

namespace {

std::vector<std::uint8_t> encode(const track_command_t& m) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  REQUIRE(m.encode(b.data(), 0, static_cast<int>(b.size())) == static_cast<int>(b.size()));
  return b;
}

track_command_t reset_from(const std::string& source) {
  track_command_t m{};
  m.kind = track_command_t::KIND_RESET;
  m.source = source;
  return m;
}

// Offset of the source's int32 length: the 8-byte fingerprint, then utime.
constexpr std::size_t kLengthAt = 16;

void put_be32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  b[at] = static_cast<std::uint8_t>(v >> 24);
  b[at + 1] = static_cast<std::uint8_t>(v >> 16);
  b[at + 2] = static_cast<std::uint8_t>(v >> 8);
  b[at + 3] = static_cast<std::uint8_t>(v);
}

}  // namespace

TEST_CASE("a command encoded by lcm-gen decodes with every field") {
  track_command_t m{};
  m.utime = 123456789;
  m.source = "gcs";
  m.kind = track_command_t::KIND_START;
  m.position[0] = 1.5;
  m.position[2] = -2.0;
  m.velocity[1] = 0.25;
  m.init_mode = track_command_t::INIT_DETECT;
  const auto d = decode_command(encode(m));
  REQUIRE(d.message);
  CHECK(d.error.empty());
  CHECK(d.message->utime == 123456789);
  CHECK(d.message->source == "gcs");
  CHECK(d.message->kind == track_command_t::KIND_START);
  CHECK(d.message->position[0] == 1.5);
  CHECK(d.message->position[2] == -2.0);
  CHECK(d.message->velocity[1] == 0.25);
  CHECK(d.message->init_mode == track_command_t::INIT_DETECT);
  CHECK(decode_command(encode(reset_from(""))).message);  // an empty source is one NUL byte
}

TEST_CASE("the 28-byte packets that made lcm-gen's decoder throw are refused with the reason") {
  // The right fingerprint, then a source length of 0 or 0xFFFFFFFF and nothing else of worth.
  std::vector<std::uint8_t> b = encode(reset_from(""));
  b.resize(28);
  for (const std::uint32_t length : {0U, 0xFFFFFFFFU, 0x80000000U}) {
    INFO("length " << length);
    put_be32(b, kLengthAt, length);
    const auto d = decode_command(b);
    CHECK_FALSE(d.message);
    CHECK_THAT(d.error, Catch::StartsWith("undecodable command"));
  }
  // The same lengths in a message of full size.
  std::vector<std::uint8_t> full = encode(reset_from("abc"));
  for (const std::uint32_t length : {0U, 0xFFFFFFFFU}) {
    put_be32(full, kLengthAt, length);
    const auto d = decode_command(full);
    CHECK_FALSE(d.message);
    CHECK_THAT(d.error, Catch::Contains("source length"));
  }
}

TEST_CASE("lengths, sizes and terminators that do not add up are refused before decoding") {
  const std::vector<std::uint8_t> good = encode(reset_from("abc"));
  SECTION("a length beyond the message") {
    auto b = good;
    put_be32(b, kLengthAt, 5);
    CHECK_THAT(decode_command(b).error, Catch::Contains("where its source length gives"));
  }
  SECTION("a length beyond any command's source, in a datagram that large") {
    auto b = good;
    put_be32(b, kLengthAt, 60000);
    b.resize(20 + 60000 + 50);
    CHECK_THAT(decode_command(b).error, Catch::Contains("is outside [1, 1024]"));
  }
  SECTION("trailing bytes") {
    auto b = good;
    b.push_back(0);
    CHECK_THAT(decode_command(b).error, Catch::Contains("where its source length gives"));
  }
  SECTION("a source without its terminating NUL") {
    auto b = good;
    b[kLengthAt + 4 + 3] = 'x';
    CHECK(decode_command(b).error == "undecodable command: the source is not terminated");
  }
  SECTION("a source with a NUL inside it") {
    auto b = good;
    b[kLengthAt + 4 + 1] = 0;
    CHECK(decode_command(b).error == "undecodable command: the source holds a NUL before its end");
  }
  SECTION("another type's fingerprint") {
    auto b = good;
    b[0] ^= 0xFF;
    CHECK_THAT(decode_command(b).error, Catch::Contains("not a uavtrack.track_command_t"));
  }
  SECTION("every truncation") {
    for (std::size_t n = 0; n < good.size(); ++n) {
      INFO("first " << n << " bytes");
      const auto d = decode_command(std::span(good).first(n));
      CHECK_FALSE(d.message);
      CHECK_FALSE(d.error.empty());
    }
  }
}

TEST_CASE("random bytes never decode by accident and never throw") {
  std::mt19937 rng(14);
  std::uniform_int_distribution<int> byte(0, 255), size(0, 200);
  const std::vector<std::uint8_t> good = encode(reset_from("gcs"));
  int decoded = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> b(static_cast<std::size_t>(size(rng)));
    for (auto& x : b) x = static_cast<std::uint8_t>(byte(rng));
    // Half keep the right fingerprint, so that the checks after it are exercised.
    if (i % 2 == 0 && b.size() >= 8) std::copy(good.begin(), good.begin() + 8, b.begin());
    const auto d = decode_command(b);
    CHECK(d.message.has_value() == d.error.empty());
    decoded += d.message ? 1 : 0;
  }
  CHECK(decoded == 0);
}
