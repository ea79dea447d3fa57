#pragma once
// The two checksums of a control frame.
//
// CRC16: CRC-16/MCRF4XX family (poly 0x1021, reflected), LSB-first register started at the
// protocol seed 0x4C49 as is, no final XOR. Check value for "123456789": 0xAB4E.
// CRC32: CRC-32/ISO-HDLC (zlib) family, LSB-first register started at seed ^ 0xFFFFFFFF, final
// XOR 0xFFFFFFFF, i.e. zlib's crc32(data, 0x564F580A). Check value for "123456789": 0xB08DB5B1.

#include <cstdint>
#include <span>

namespace uavtrack::driver {

std::uint16_t crc16(std::span<const std::uint8_t> bytes);
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace uavtrack::driver
