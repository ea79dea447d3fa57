// libFuzzer target: the LCM command decoder, which every host on the multicast group can reach.
// Whatever it accepts must be exactly what lcm-gen's encoder writes for the decoded message.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "command_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto d = uavtrack::lcm_io::decode_command(std::span<const std::uint8_t>(data, size));
  if (d.message.has_value() == !d.error.empty()) std::abort();
  if (!d.message) return 0;
  std::vector<std::uint8_t> again(static_cast<std::size_t>(d.message->getEncodedSize()));
  if (d.message->encode(again.data(), 0, static_cast<int>(again.size())) !=
      static_cast<int>(again.size()))
    std::abort();
  if (again.size() != size || !std::equal(again.begin(), again.end(), data)) std::abort();
  return 0;
}
