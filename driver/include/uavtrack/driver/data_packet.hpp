#pragma once
// Point-cloud and IMU data packets: header, every data type 0-8, decode and encode.
//
// Decoding writes points straight into a caller-provided span of core::Point (no allocation).
// Point times are t = packet time + i * record interval (i the record index); the returns of
// one record share its time and are written consecutively. Spherical returns are converted to
// Cartesian metres. No-return slots are kept as (0, 0, 0) for the consumer to skip and count.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "uavtrack/core/point.hpp"
#include "uavtrack/driver/packet_layout.hpp"
#include "uavtrack/driver/protocol_constants.hpp"
#include "uavtrack/driver/result.hpp"
#include "uavtrack/driver/timestamp.hpp"

namespace uavtrack::driver {

// The 18-byte data-packet header.
struct PacketHeader {
  std::uint8_t version = protocol::kDataPacketVersion;
  std::uint8_t slot = 1;      // 1 for a direct connection
  std::uint8_t lidar_id = 1;  // 1 for Horizon
  std::uint8_t reserved = 0;
  std::uint32_t status_code = 0;  // decode with decode_status_code()
  TimestampType timestamp_type = TimestampType::none;
  DataType data_type = DataType::extended_cartesian;
  std::array<std::uint8_t, 8> timestamp{};  // time of the first record; see decode_timestamp()
  bool operator==(const PacketHeader&) const = default;
};

// Reads the header: truncated below 18 bytes, bad_version unless 5, unknown_type above 8.
Result<PacketHeader> decode_packet_header(std::span<const std::uint8_t> datagram);

// A header for `type` stamped with `time_ns` in the given timestamp type.
Result<PacketHeader, EncodeError> make_packet_header(DataType type, TimestampType timestamp_type,
                                                     std::int64_t time_ns,
                                                     std::uint32_t status_code = 0);

// What a point packet decoded to; the points themselves are in the caller's span.
struct PointPacket {
  PacketHeader header;
  core::TimeNs time_ns = 0;  // time of the first record
  std::size_t record_count = 0;
  std::size_t point_count = 0;  // record_count * returns per record; out[0 .. point_count)
};

// Decodes a point packet (any data type but IMU) into out[0 .. point_count).
// The datagram must hold 1 .. records_per_packet whole records (length_mismatch otherwise);
// output_too_small if `out` is shorter than the point count (kMaxPointsPerPacket always fits);
// wrong_data_type for an IMU packet; timestamp errors as decode_timestamp().
Result<PointPacket> decode_point_packet(std::span<const std::uint8_t> datagram,
                                        std::span<core::Point> out);

struct ImuSample {
  std::array<float, 3> gyro_rad_s{};  // x, y, z
  std::array<float, 3> acc_g{};       // x, y, z
  bool operator==(const ImuSample&) const = default;
};

struct ImuPacket {
  PacketHeader header;
  core::TimeNs time_ns = 0;
  ImuSample sample;
};

// Decodes an IMU packet (data type 6, exactly 42 bytes).
Result<ImuPacket> decode_imu_packet(std::span<const std::uint8_t> datagram);

// Encodes `points` as one packet of header.data_type into `out`; returns the packet size.
// The point count must be whole records, 1 .. records_per_packet of them. Point times are not
// encoded (the packet time is header.timestamp). Cartesian coordinates are rounded to mm; for
// spherical types the record's angles come from its first return with a nonzero range.
Result<std::size_t, EncodeError> encode_point_packet(std::span<std::uint8_t> out,
                                                     const PacketHeader& header,
                                                     std::span<const core::Point> points);

// Encodes one IMU sample; header.data_type must be DataType::imu.
Result<std::size_t, EncodeError> encode_imu_packet(std::span<std::uint8_t> out,
                                                   const PacketHeader& header,
                                                   const ImuSample& sample);

}  // namespace uavtrack::driver
