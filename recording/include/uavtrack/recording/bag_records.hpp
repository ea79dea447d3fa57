#pragma once
// ROS 1 bag format 2.0 records (the ROS wiki's "Bags/Format/2.0"): after the line
// "#ROSBAG V2.0\n", records of [u32 header length][header: fields of u32 length + "name=value"]
// [u32 data length][data]. Ops: 0x03 bag header, 0x05 chunk, 0x07 connection, 0x02 message
// data, 0x04 index data, 0x06 chunk info. Sans-IO: these parse bytes already in memory.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace uavtrack::recording {

inline constexpr std::string_view kBagVersionLine = "#ROSBAG V2.0\n";

namespace bag_op {
inline constexpr std::uint8_t message_data = 0x02;
inline constexpr std::uint8_t bag_header = 0x03;
inline constexpr std::uint8_t index_data = 0x04;
inline constexpr std::uint8_t chunk = 0x05;
inline constexpr std::uint8_t chunk_info = 0x06;
inline constexpr std::uint8_t connection = 0x07;
}  // namespace bag_op

// The fields of a record header (or of a connection record's data), as views into its bytes.
struct BagFields {
  std::vector<std::pair<std::string_view, std::span<const std::uint8_t>>> fields;

  std::optional<std::span<const std::uint8_t>> find(std::string_view name) const;
  std::optional<std::uint8_t> u8(std::string_view name) const;
  std::optional<std::uint32_t> u32(std::string_view name) const;
  std::optional<std::uint64_t> u64(std::string_view name) const;
  // A ROS time field (u32 sec, u32 nsec) as ns.
  std::optional<std::int64_t> time_ns(std::string_view name) const;
  std::optional<std::string> str(std::string_view name) const;
};

// Splits header bytes into fields; false with error on a field that runs past the end or has no
// '='.
bool parse_bag_fields(std::span<const std::uint8_t> bytes, BagFields& out, std::string& error);

struct BagRecordView {
  std::size_t offset = 0;  // where the record starts in the buffer
  BagFields header;
  std::span<const std::uint8_t> data;
};

enum class RecordStep { record, end, cut, bad };
// The record at `pos` of a buffer of records (a chunk's contents); pos moves past it.
// end: pos is at the end. cut: the buffer ends inside the record. bad: error says why.
RecordStep next_record(std::span<const std::uint8_t> buffer, std::size_t& pos, BagRecordView& r,
                       std::string& error);

// Appends one record (header fields in order, then data) to out: for writers and tests.
void append_record(std::vector<std::uint8_t>& out,
                   const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& fields,
                   std::span<const std::uint8_t> data);

// Little-endian field values for append_record.
std::vector<std::uint8_t> field_u8(std::uint8_t v);
std::vector<std::uint8_t> field_u32(std::uint32_t v);
std::vector<std::uint8_t> field_u64(std::uint64_t v);
std::vector<std::uint8_t> field_time(std::int64_t ns);
std::vector<std::uint8_t> field_str(std::string_view s);

}  // namespace uavtrack::recording
