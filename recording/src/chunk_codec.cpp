#include "uavtrack/recording/chunk_codec.hpp"

#include <bzlib.h>
#include <lz4frame.h>

#include <algorithm>

namespace uavtrack::recording {

ChunkCompression chunk_compression(const std::string& name) {
  if (name == "none") return ChunkCompression::none;
  if (name == "bz2") return ChunkCompression::bz2;
  if (name == "lz4") return ChunkCompression::lz4;
  return ChunkCompression::unknown;
}

const char* to_string(ChunkCompression c) {
  switch (c) {
    case ChunkCompression::none:
      return "none";
    case ChunkCompression::bz2:
      return "bz2";
    case ChunkCompression::lz4:
      return "lz4";
    case ChunkCompression::unknown:
      break;
  }
  return "unknown";
}

namespace {

Decompressed bz2(std::span<const std::uint8_t> in, std::size_t expected,
                 std::vector<std::uint8_t>& out) {
  Decompressed d;
  bz_stream s{};
  if (BZ2_bzDecompressInit(&s, 0, 0) != BZ_OK) {
    d.error = "bz2: cannot start the decoder";
    return d;
  }
  out.resize(expected);
  s.next_in = const_cast<char*>(reinterpret_cast<const char*>(in.data()));
  s.avail_in = static_cast<unsigned>(in.size());
  s.next_out = reinterpret_cast<char*>(out.data());
  s.avail_out = static_cast<unsigned>(out.size());
  const int rc = BZ2_bzDecompress(&s);
  const std::size_t produced = expected - s.avail_out;
  BZ2_bzDecompressEnd(&s);
  out.resize(produced);
  if (rc == BZ_STREAM_END && produced == expected) {
    d.complete = true;
  } else if (rc == BZ_STREAM_END || rc == BZ_OK) {
    d.error = "bz2: the stream gives " + std::to_string(produced) + " of " +
              std::to_string(expected) + " bytes";
  } else {
    d.error = "bz2: corrupt data (libbz2 error " + std::to_string(rc) + ") after " +
              std::to_string(produced) + " bytes";
  }
  return d;
}

Decompressed lz4(std::span<const std::uint8_t> in, std::size_t expected,
                 std::vector<std::uint8_t>& out) {
  Decompressed d;
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
    d.error = "lz4: cannot start the decoder";
    return d;
  }
  out.resize(expected);
  std::size_t in_at = 0, out_at = 0, hint = 1;
  while (in_at < in.size() && out_at < out.size() && hint != 0) {
    std::size_t src = in.size() - in_at, dst = out.size() - out_at;
    hint = LZ4F_decompress(ctx, out.data() + out_at, &dst, in.data() + in_at, &src, nullptr);
    if (LZ4F_isError(hint)) {
      d.error = std::string("lz4: ") + LZ4F_getErrorName(hint) + " after " +
                std::to_string(out_at) + " bytes";
      break;
    }
    in_at += src;
    out_at += dst;
    if (src == 0 && dst == 0) break;
  }
  LZ4F_freeDecompressionContext(ctx);
  out.resize(out_at);
  if (d.error.empty()) {
    if (out_at == expected)
      d.complete = true;
    else
      d.error = "lz4: the stream gives " + std::to_string(out_at) + " of " +
                std::to_string(expected) + " bytes";
  }
  return d;
}

}  // namespace

Decompressed decompress_chunk(ChunkCompression c, std::span<const std::uint8_t> in,
                              std::size_t expected_size, std::vector<std::uint8_t>& out) {
  switch (c) {
    case ChunkCompression::none: {
      out.assign(in.begin(),
                 in.begin() + static_cast<std::ptrdiff_t>(std::min(in.size(), expected_size)));
      Decompressed d;
      d.complete = in.size() == expected_size;
      if (!d.complete)
        d.error = "holds " + std::to_string(in.size()) + " of " + std::to_string(expected_size) +
                  " bytes";
      return d;
    }
    case ChunkCompression::bz2:
      return bz2(in, expected_size, out);
    case ChunkCompression::lz4:
      return lz4(in, expected_size, out);
    case ChunkCompression::unknown:
      break;
  }
  out.clear();
  Decompressed d;
  d.error = "unknown compression";
  return d;
}

std::vector<std::uint8_t> compress_chunk(ChunkCompression c, std::span<const std::uint8_t> in) {
  std::vector<std::uint8_t> out;
  if (c == ChunkCompression::bz2) {
    unsigned n = static_cast<unsigned>(in.size() + in.size() / 100 + 601);
    out.resize(n);
    if (BZ2_bzBuffToBuffCompress(reinterpret_cast<char*>(out.data()), &n,
                                 const_cast<char*>(reinterpret_cast<const char*>(in.data())),
                                 static_cast<unsigned>(in.size()), 9, 0, 0) != BZ_OK)
      return {};
    out.resize(n);
  } else if (c == ChunkCompression::lz4) {
    out.resize(LZ4F_compressFrameBound(in.size(), nullptr));
    const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr);
    if (LZ4F_isError(n)) return {};
    out.resize(n);
  } else {
    out.assign(in.begin(), in.end());
  }
  return out;
}

}  // namespace uavtrack::recording
