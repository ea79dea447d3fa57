#pragma once
// A bag chunk's compression: "none", "bz2" (libbz2) or "lz4" (the LZ4 frame format, liblz4).
// Streaming decoders, so a chunk cut short still gives the bytes before the cut.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace uavtrack::recording {

enum class ChunkCompression { none, bz2, lz4, unknown };
ChunkCompression chunk_compression(const std::string& name);
const char* to_string(ChunkCompression c);

struct Decompressed {
  bool complete = false;  // the whole stream decoded to expected_size bytes
  std::string error;      // why not, when not complete
};
// Replaces out with the decompressed bytes (as many as decode when the input is cut short).
Decompressed decompress_chunk(ChunkCompression c, std::span<const std::uint8_t> in,
                              std::size_t expected_size, std::vector<std::uint8_t>& out);

// Compresses in (for writers and tests): bz2 or lz4 frames, or a copy for none.
std::vector<std::uint8_t> compress_chunk(ChunkCompression c, std::span<const std::uint8_t> in);

}  // namespace uavtrack::recording
