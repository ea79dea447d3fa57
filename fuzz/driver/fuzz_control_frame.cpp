// libFuzzer target: control-frame and message decoding.
//
// Each input is decoded as received, then again with its length field and both CRCs repaired,
// so that the payload decoders see inputs that pass the frame checks. Whatever decodes to a
// message must re-encode to the same bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <variant>

#include "uavtrack/driver/byte_io.hpp"
#include "uavtrack/driver/commands.hpp"
#include "uavtrack/driver/control_frame.hpp"
#include "uavtrack/driver/crc.hpp"

using namespace uavtrack::driver;

namespace {

void check_message(std::span<const std::uint8_t> bytes) {
  const auto frame = decode_control_frame(bytes);
  if (!frame) return;
  const auto message = decode_message(*frame);
  if (!message) return;
  const bool ack_typed_handshake =
      frame->cmd_type == CmdType::ack && std::holds_alternative<HandshakeRequest>(*message);
  if (ack_typed_handshake) return;  // re-encoded as a CMD by design
  std::array<std::uint8_t, kMaxMessageFrame> out{};
  const auto n = encode_message(out, frame->seq, *message);
  if (!n || *n != bytes.size() || std::memcmp(out.data(), bytes.data(), *n) != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  check_message({data, size});

  // The same bytes as a well-formed frame: sof, version, length and CRCs repaired.
  if (size < protocol::kFrameOverhead || size > protocol::kMaxFrameLength) return 0;
  std::array<std::uint8_t, protocol::kMaxFrameLength> fixed{};
  std::memcpy(fixed.data(), data, size);
  fixed[0] = protocol::kSof;
  fixed[1] = protocol::kControlVersion;
  fixed[4] = static_cast<std::uint8_t>(fixed[4] % 3);
  store_le<std::uint16_t>(fixed.data() + 2, static_cast<std::uint16_t>(size));
  store_le<std::uint16_t>(fixed.data() + 7, crc16(std::span<const std::uint8_t>(fixed).first(7)));
  store_le<std::uint32_t>(fixed.data() + size - 4,
                          crc32(std::span<const std::uint8_t>(fixed).first(size - 4)));
  const std::span<const std::uint8_t> repaired(fixed.data(), size);
  if (!decode_control_frame(repaired)) std::abort();  // a repaired frame always passes
  check_message(repaired);
  return 0;
}
