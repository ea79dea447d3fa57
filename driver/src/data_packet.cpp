#include "uavtrack/driver/data_packet.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "uavtrack/driver/byte_io.hpp"

namespace uavtrack::driver {

namespace {

constexpr std::size_t kSlotOffset = 1;
constexpr std::size_t kIdOffset = 2;
constexpr std::size_t kReservedOffset = 3;
constexpr std::size_t kStatusOffset = 4;
constexpr std::size_t kTimestampTypeOffset = 8;
constexpr std::size_t kDataTypeOffset = 9;
constexpr std::size_t kTimestampOffset = 10;
constexpr std::size_t kPointsOffset = protocol::kDataHeaderSize;

constexpr float kMmToM = 0.001F;
constexpr double kMmPerM = 1000.0;
constexpr float kCentidegToRad = static_cast<float>(std::numbers::pi / 18000.0);
constexpr double kRadToCentideg = 18000.0 / std::numbers::pi;

PacketHeader read_header(const std::uint8_t* p) {
  PacketHeader h;
  h.version = p[0];
  h.slot = p[kSlotOffset];
  h.lidar_id = p[kIdOffset];
  h.reserved = p[kReservedOffset];
  h.status_code = load_le<std::uint32_t>(p + kStatusOffset);
  h.timestamp_type = static_cast<TimestampType>(p[kTimestampTypeOffset]);
  h.data_type = static_cast<DataType>(p[kDataTypeOffset]);
  std::memcpy(h.timestamp.data(), p + kTimestampOffset, h.timestamp.size());
  return h;
}

void write_header(std::uint8_t* p, const PacketHeader& h) {
  p[0] = h.version;
  p[kSlotOffset] = h.slot;
  p[kIdOffset] = h.lidar_id;
  p[kReservedOffset] = h.reserved;
  store_le<std::uint32_t>(p + kStatusOffset, h.status_code);
  p[kTimestampTypeOffset] = static_cast<std::uint8_t>(h.timestamp_type);
  p[kDataTypeOffset] = static_cast<std::uint8_t>(h.data_type);
  std::memcpy(p + kTimestampOffset, h.timestamp.data(), h.timestamp.size());
}

// ---- Decoding records -----------------------------------------------------------------------

template <DataType T>
void decode_records(const std::uint8_t* rec, std::size_t records, core::TimeNs t0,
                    core::Point* out) {
  constexpr PacketLayout L = layout_of(T);
  for (std::size_t i = 0; i < records; ++i, rec += L.record_size) {
    const core::TimeNs t = t0 + static_cast<core::TimeNs>(i) * L.record_interval_ns;
    if constexpr (L.format == PointFormat::cartesian) {
      for (std::size_t k = 0; k < L.returns_per_record; ++k) {
        const std::uint8_t* r = rec + L.first_return_offset + k * L.return_stride;
        core::Point& q = *out++;
        q.x = static_cast<float>(load_le<std::int32_t>(r)) * kMmToM;
        q.y = static_cast<float>(load_le<std::int32_t>(r + 4)) * kMmToM;
        q.z = static_cast<float>(load_le<std::int32_t>(r + 8)) * kMmToM;
        q.reflectivity = r[L.reflectivity_offset];
        q.tag = L.has_tag ? r[L.tag_offset] : 0;
        q.t_ns = t;
      }
    } else {
      // theta: zenith angle, phi: azimuth; x = r sin(theta) cos(phi), y = r sin(theta) sin(phi),
      // z = r cos(theta).
      const float theta =
          static_cast<float>(load_le<std::uint16_t>(rec + L.theta_offset)) * kCentidegToRad;
      const float phi =
          static_cast<float>(load_le<std::uint16_t>(rec + L.theta_offset + 2)) * kCentidegToRad;
      const float sin_theta = std::sin(theta);
      const float ux = sin_theta * std::cos(phi);
      const float uy = sin_theta * std::sin(phi);
      const float uz = std::cos(theta);
      for (std::size_t k = 0; k < L.returns_per_record; ++k) {
        const std::uint8_t* r = rec + L.first_return_offset + k * L.return_stride;
        const float depth = static_cast<float>(load_le<std::uint32_t>(r)) * kMmToM;
        core::Point& q = *out++;
        q.x = depth * ux;
        q.y = depth * uy;
        q.z = depth * uz;
        q.reflectivity = r[L.reflectivity_offset];
        q.tag = L.has_tag ? r[L.tag_offset] : 0;
        q.t_ns = t;
      }
    }
  }
}

using DecodeRecordsFn = void (*)(const std::uint8_t*, std::size_t, core::TimeNs, core::Point*);

constexpr std::array<DecodeRecordsFn, kDataTypeCount> kDecoders{
    &decode_records<DataType::cartesian>,
    &decode_records<DataType::spherical>,
    &decode_records<DataType::extended_cartesian>,
    &decode_records<DataType::extended_spherical>,
    &decode_records<DataType::dual_extended_cartesian>,
    &decode_records<DataType::dual_extended_spherical>,
    nullptr,  // IMU
    &decode_records<DataType::triple_extended_cartesian>,
    &decode_records<DataType::triple_extended_spherical>,
};

// ---- Encoding records -----------------------------------------------------------------------

// Rounds metres to integer millimetres if the result fits [lo, hi].
bool to_mm(double metres, double lo, double hi, std::int64_t& mm) {
  const double v = std::round(metres * kMmPerM);
  if (!std::isfinite(v) || v < lo || v > hi) return false;
  mm = static_cast<std::int64_t>(v);
  return true;
}

bool write_cartesian_return(std::uint8_t* r, const PacketLayout& l, const core::Point& p) {
  constexpr double kLo = std::numeric_limits<std::int32_t>::min();
  constexpr double kHi = std::numeric_limits<std::int32_t>::max();
  std::int64_t x = 0;
  std::int64_t y = 0;
  std::int64_t z = 0;
  if (!to_mm(p.x, kLo, kHi, x) || !to_mm(p.y, kLo, kHi, y) || !to_mm(p.z, kLo, kHi, z)) {
    return false;
  }
  store_le<std::int32_t>(r, static_cast<std::int32_t>(x));
  store_le<std::int32_t>(r + 4, static_cast<std::int32_t>(y));
  store_le<std::int32_t>(r + 8, static_cast<std::int32_t>(z));
  r[l.reflectivity_offset] = p.reflectivity;
  if (l.has_tag) r[l.tag_offset] = p.tag;
  return true;
}

double range_of(const core::Point& p) {
  const double x = p.x;
  const double y = p.y;
  const double z = p.z;
  return std::sqrt(x * x + y * y + z * z);
}

bool write_spherical_record(std::uint8_t* rec, const PacketLayout& l, const core::Point* returns) {
  constexpr double kHi = std::numeric_limits<std::uint32_t>::max();
  // The record's direction comes from its first return with a range.
  std::uint16_t theta = 0;
  std::uint16_t phi = 0;
  for (std::size_t k = 0; k < l.returns_per_record; ++k) {
    const core::Point& p = returns[k];
    const double r = range_of(p);
    if (!std::isfinite(r)) return false;
    if (r <= 0.0) continue;
    const double zenith = std::acos(std::clamp(static_cast<double>(p.z) / r, -1.0, 1.0));
    double azimuth = std::atan2(static_cast<double>(p.y), static_cast<double>(p.x));
    if (azimuth < 0.0) azimuth += 2.0 * std::numbers::pi;
    theta = static_cast<std::uint16_t>(std::lround(zenith * kRadToCentideg));
    phi = static_cast<std::uint16_t>(std::lround(azimuth * kRadToCentideg));
    if (phi >= 36000) phi = 0;
    break;
  }
  store_le<std::uint16_t>(rec + l.theta_offset, theta);
  store_le<std::uint16_t>(rec + l.theta_offset + 2, phi);
  for (std::size_t k = 0; k < l.returns_per_record; ++k) {
    const core::Point& p = returns[k];
    std::uint8_t* r = rec + l.first_return_offset + k * l.return_stride;
    std::int64_t depth = 0;
    if (!to_mm(range_of(p), 0.0, kHi, depth)) return false;
    store_le<std::uint32_t>(r, static_cast<std::uint32_t>(depth));
    r[l.reflectivity_offset] = p.reflectivity;
    if (l.has_tag) r[l.tag_offset] = p.tag;
  }
  return true;
}

}  // namespace

Result<PacketHeader> decode_packet_header(std::span<const std::uint8_t> datagram) {
  if (datagram.size() < protocol::kDataHeaderSize) return DecodeError::truncated;
  if (datagram[0] != protocol::kDataPacketVersion) return DecodeError::bad_version;
  if (find_layout(datagram[kDataTypeOffset]) == nullptr) return DecodeError::unknown_type;
  return read_header(datagram.data());
}

Result<PacketHeader, EncodeError> make_packet_header(DataType type, TimestampType timestamp_type,
                                                     std::int64_t time_ns,
                                                     std::uint32_t status_code) {
  auto stamp = encode_timestamp(timestamp_type, time_ns);
  if (!stamp) return stamp.error();
  PacketHeader h;
  h.status_code = status_code;
  h.timestamp_type = timestamp_type;
  h.data_type = type;
  h.timestamp = *stamp;
  return h;
}

Result<PointPacket> decode_point_packet(std::span<const std::uint8_t> datagram,
                                        std::span<core::Point> out) {
  auto header = decode_packet_header(datagram);
  if (!header) return header.error();
  const PacketLayout& l = layout_of(header->data_type);
  if (l.format == PointFormat::imu) return DecodeError::wrong_data_type;

  const std::size_t body = datagram.size() - protocol::kDataHeaderSize;
  if (body == 0) return DecodeError::truncated;
  if (body % l.record_size != 0) return DecodeError::length_mismatch;
  const std::size_t records = body / l.record_size;
  if (records > l.records_per_packet) return DecodeError::length_mismatch;
  const std::size_t points = records * l.returns_per_record;
  if (out.size() < points) return DecodeError::output_too_small;

  auto t0 = decode_timestamp(header->timestamp_type, header->timestamp);
  if (!t0) return t0.error();

  kDecoders[static_cast<std::size_t>(header->data_type)](datagram.data() + kPointsOffset, records,
                                                         *t0, out.data());
  PointPacket packet;
  packet.header = *header;
  packet.time_ns = *t0;
  packet.record_count = records;
  packet.point_count = points;
  return packet;
}

Result<ImuPacket> decode_imu_packet(std::span<const std::uint8_t> datagram) {
  auto header = decode_packet_header(datagram);
  if (!header) return header.error();
  const PacketLayout& l = layout_of(DataType::imu);
  if (header->data_type != DataType::imu) return DecodeError::wrong_data_type;
  if (datagram.size() < l.full_packet_size()) return DecodeError::truncated;
  if (datagram.size() > l.full_packet_size()) return DecodeError::length_mismatch;

  auto t0 = decode_timestamp(header->timestamp_type, header->timestamp);
  if (!t0) return t0.error();

  const std::uint8_t* p = datagram.data() + kPointsOffset;
  ImuPacket packet;
  packet.header = *header;
  packet.time_ns = *t0;
  for (std::size_t i = 0; i < 3; ++i) {
    packet.sample.gyro_rad_s[i] = load_le<float>(p + 4 * i);
    packet.sample.acc_g[i] = load_le<float>(p + 12 + 4 * i);
  }
  return packet;
}

Result<std::size_t, EncodeError> encode_point_packet(std::span<std::uint8_t> out,
                                                     const PacketHeader& header,
                                                     std::span<const core::Point> points) {
  const PacketLayout* found = find_layout(static_cast<std::uint8_t>(header.data_type));
  if (found == nullptr || found->format == PointFormat::imu) return EncodeError::wrong_data_type;
  const PacketLayout& l = *found;
  if (points.empty() || points.size() % l.returns_per_record != 0 ||
      points.size() > l.max_points()) {
    return EncodeError::bad_point_count;
  }
  const std::size_t records = points.size() / l.returns_per_record;
  const std::size_t size = protocol::kDataHeaderSize + records * l.record_size;
  if (out.size() < size) return EncodeError::buffer_too_small;

  write_header(out.data(), header);
  std::uint8_t* rec = out.data() + kPointsOffset;
  std::memset(rec, 0, size - kPointsOffset);
  const core::Point* p = points.data();
  for (std::size_t i = 0; i < records; ++i, rec += l.record_size, p += l.returns_per_record) {
    if (l.format == PointFormat::cartesian) {
      for (std::size_t k = 0; k < l.returns_per_record; ++k) {
        if (!write_cartesian_return(rec + l.first_return_offset + k * l.return_stride, l, p[k])) {
          return EncodeError::value_out_of_range;
        }
      }
    } else if (!write_spherical_record(rec, l, p)) {
      return EncodeError::value_out_of_range;
    }
  }
  return size;
}

Result<std::size_t, EncodeError> encode_imu_packet(std::span<std::uint8_t> out,
                                                   const PacketHeader& header,
                                                   const ImuSample& sample) {
  if (header.data_type != DataType::imu) return EncodeError::wrong_data_type;
  const std::size_t size = layout_of(DataType::imu).full_packet_size();
  if (out.size() < size) return EncodeError::buffer_too_small;
  write_header(out.data(), header);
  std::uint8_t* p = out.data() + kPointsOffset;
  for (std::size_t i = 0; i < 3; ++i) {
    store_le<float>(p + 4 * i, sample.gyro_rad_s[i]);
    store_le<float>(p + 12 + 4 * i, sample.acc_g[i]);
  }
  return size;
}

}  // namespace uavtrack::driver
