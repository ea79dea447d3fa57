#include "command_decoder.hpp"

#include <algorithm>
#include <string>

namespace uavtrack::lcm_io {

namespace {

// The encoding of track_command_t (LCM: big-endian, fields in declaration order): the type's
// 8-byte fingerprint, utime (8), the source as an int32 length that counts its terminating NUL
// followed by that many bytes, kind (1), position and velocity (6 doubles), init_mode (1).
constexpr std::size_t kFingerprintSize = 8;
constexpr std::size_t kBeforeSource = kFingerprintSize + 8 + 4;
constexpr std::size_t kAfterSource = 1 + 6 * 8 + 1;
// A command's source is at most 64 characters (parse_command); this bound refuses a message far
// beyond that before any allocation, whatever the datagram's size.
constexpr std::size_t kMaxSourceBytes = 1024;

std::int32_t read_be32(const std::uint8_t* p) {
  const std::uint32_t u = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                          (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
  return static_cast<std::int32_t>(u);
}

DecodedCommand fail(std::string why) {
  DecodedCommand d;
  d.error = std::move(why);
  return d;
}

std::string bytes_text(std::size_t n) { return std::to_string(n) + " bytes"; }

}  // namespace

DecodedCommand decode_command(std::span<const std::uint8_t> bytes) noexcept {
  try {
    const std::size_t size = bytes.size();
    if (size < kBeforeSource + 1 + kAfterSource)
      return fail("undecodable command: " + bytes_text(size) + ", shorter than any command");
    const std::int32_t length = read_be32(bytes.data() + kBeforeSource - 4);
    if (length < 1 || static_cast<std::size_t>(length) > kMaxSourceBytes)
      return fail("undecodable command: source length " + std::to_string(length) +
                  " is outside [1, " + std::to_string(kMaxSourceBytes) + "]");
    const auto source_bytes = static_cast<std::size_t>(length);
    const std::size_t expected = kBeforeSource + source_bytes + kAfterSource;
    if (size != expected)
      return fail("undecodable command: " + bytes_text(size) + " where its source length gives " +
                  bytes_text(expected));
    if (bytes[kBeforeSource + source_bytes - 1] != 0)
      return fail("undecodable command: the source is not terminated");
    // LCM's decoder would cut the string at the first NUL, so such a source is not what was sent.
    const auto source = bytes.subspan(kBeforeSource, source_bytes - 1);
    if (std::find(source.begin(), source.end(), std::uint8_t{0}) != source.end())
      return fail("undecodable command: the source holds a NUL before its end");
    uavtrack::track_command_t m;
    if (m.decode(bytes.data(), 0, static_cast<int>(size)) != static_cast<int>(size))
      return fail("undecodable command: " + bytes_text(size) +
                  " that are not a uavtrack.track_command_t (fingerprint or layout)");
    DecodedCommand d;
    d.message = std::move(m);
    return d;
  } catch (...) {  // allocation, or a decoder that still finds something to throw on
    return fail("undecodable command: the decoder failed");
  }
}

}  // namespace uavtrack::lcm_io
