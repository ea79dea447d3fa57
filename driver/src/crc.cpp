#include "uavtrack/driver/crc.hpp"

#include <boost/crc.hpp>
#include <cstddef>

#include "uavtrack/driver/protocol_constants.hpp"

namespace uavtrack::driver {

namespace {

// Boost.CRC takes the initial remainder in the unreflected (Williams) form; our seeds describe
// the LSB-first register, so they are bit-reversed here.
template <class U>
constexpr U reflect_bits(U v) {
  U out = 0;
  for (std::size_t i = 0; i < sizeof(U) * 8; ++i) {
    out = static_cast<U>((out << 1) | ((v >> i) & 1U));
  }
  return out;
}

constexpr std::uint16_t kCrc16Init = reflect_bits<std::uint16_t>(protocol::kCrc16Seed);
constexpr std::uint32_t kCrc32Init =
    reflect_bits<std::uint32_t>(protocol::kCrc32Seed ^ 0xFFFFFFFFU);
static_assert(kCrc16Init == 0x9232);
static_assert(kCrc32Init == 0xAFE50D95);

using Crc16 = boost::crc_optimal<16, 0x1021, kCrc16Init, 0x0000, true, true>;
using Crc32 = boost::crc_optimal<32, 0x04C11DB7, kCrc32Init, 0xFFFFFFFF, true, true>;

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
  Crc16 crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  Crc32 crc;
  crc.process_bytes(bytes.data(), bytes.size());
  return crc.checksum();
}

}  // namespace uavtrack::driver
