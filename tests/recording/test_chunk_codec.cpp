#include <catch2/catch.hpp>
#include <numeric>
#include <vector>

#include "uavtrack/recording/chunk_codec.hpp"

using namespace uavtrack::recording;

namespace {
std::vector<std::uint8_t> sample() {
  std::vector<std::uint8_t> v(100'000);
  std::uint32_t s = 12345;
  for (std::size_t i = 0; i < v.size(); ++i) {
    s = s * 1664525u + 1013904223u;
    // Runs of a slowly changing value with a rare random byte: compressible, not trivial.
    v[i] = (s >> 28) == 0 ? static_cast<std::uint8_t>(s >> 20) : static_cast<std::uint8_t>(i / 40);
  }
  return v;
}
}  // namespace

TEST_CASE("bz2 and lz4 chunks decompress to what was compressed") {
  const auto in = sample();
  for (const ChunkCompression c :
       {ChunkCompression::none, ChunkCompression::bz2, ChunkCompression::lz4}) {
    INFO(to_string(c));
    const auto packed = compress_chunk(c, in);
    REQUIRE_FALSE(packed.empty());
    if (c != ChunkCompression::none) CHECK(packed.size() < in.size() / 2);
    std::vector<std::uint8_t> out;
    const Decompressed d = decompress_chunk(c, packed, in.size(), out);
    CHECK(d.complete);
    CHECK(d.error.empty());
    CHECK(out == in);
  }
}

TEST_CASE("a chunk cut short gives the bytes before the cut and says so") {
  const auto in = sample();
  for (const ChunkCompression c : {ChunkCompression::bz2, ChunkCompression::lz4}) {
    INFO(to_string(c));
    auto packed = compress_chunk(c, in);
    packed.resize(packed.size() * 3 / 4);
    std::vector<std::uint8_t> out;
    const Decompressed d = decompress_chunk(c, packed, in.size(), out);
    CHECK_FALSE(d.complete);
    CHECK_THAT(d.error, Catch::Contains("of 100000 bytes"));
    CHECK(out.size() < in.size());
    CHECK(std::equal(out.begin(), out.end(), in.begin()));  // what decoded is right
  }
  std::vector<std::uint8_t> out;
  const std::vector<std::uint8_t> junk(64, 0x55);
  CHECK_FALSE(decompress_chunk(ChunkCompression::lz4, junk, 100, out).complete);
  CHECK(chunk_compression("zstd") == ChunkCompression::unknown);
}
