#pragma once
// Reads a ROS 1 bag (format 2.0) front to back over a byte stream: chunks (none, bz2, lz4) are
// decompressed one at a time and their messages handed out in file order, so memory does not grow
// with the bag. The index at the end is optional: a bag left unindexed by a crash is read the same
// way, and one cut short is read up to the damage, which error() then names (file, byte, what).

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/recording/bag_records.hpp"
#include "uavtrack/recording/byte_stream.hpp"
#include "uavtrack/recording/chunk_codec.hpp"

namespace uavtrack::recording {

struct BagConnection {
  std::uint32_t id = 0;
  std::string topic, type, md5sum, definition, callerid;
  bool latching = false;
};

struct BagMessage {
  std::uint32_t conn = 0;
  std::int64_t time_ns = 0;            // the record's time (when the recorder received it)
  std::span<const std::uint8_t> data;  // the serialized message, valid until the next call
  std::uint64_t offset = 0;            // file offset of the record, or of the chunk holding it
};

// What the index at the end of an indexed bag says.
struct BagIndex {
  std::map<std::uint32_t, std::uint64_t> messages;  // by connection
  std::int64_t start_ns = 0, end_ns = 0;            // record times
  std::uint64_t chunks = 0;
};

struct BagCounters {
  std::uint64_t records = 0;
  std::uint64_t messages = 0;
  std::array<std::uint64_t, 4> chunks{};  // by ChunkCompression
  bool unfinished_chunk = false;          // a chunk the recorder never closed
};

class BagReader {
 public:
  BagReader(ByteStream& in, std::string name);

  // Reads the version line and the bag header; false: error() says why.
  bool open();
  // Whether the bag header points at an index inside the file.
  bool indexed() const { return index_pos_ > 0 && index_pos_ < in_.size(); }
  // Reads the index (connections and chunk infos) and returns to the first record.
  bool read_index(BagIndex& out);

  enum class Next { message, end, error };
  Next next(BagMessage& m);

  const std::map<std::uint32_t, BagConnection>& connections() const { return connections_; }
  const std::string& error() const { return error_; }
  const BagCounters& counters() const { return counters_; }
  double progress() const;
  std::uint64_t index_pos() const { return index_pos_; }

 private:
  enum class Read { record, end, cut, bad };
  Read read_top_record(std::uint64_t& offset, std::string& why);
  void add_connection(const BagFields& header, std::span<const std::uint8_t> data);
  bool fail(std::uint64_t offset, const std::string& what);
  bool begin_chunk(std::uint64_t offset, bool cut);

  ByteStream& in_;
  std::string name_;
  std::uint64_t data_start_ = 0;
  std::uint64_t index_pos_ = 0;
  std::map<std::uint32_t, BagConnection> connections_;
  BagCounters counters_;
  std::string error_;

  std::vector<std::uint8_t> header_;  // the current top-level record's header bytes
  BagFields fields_;
  std::vector<std::uint8_t> data_;   // its data (what was there when cut short)
  std::uint32_t data_len_ = 0;       // its data length as the record says
  std::vector<std::uint8_t> chunk_;  // the current chunk, decompressed
  std::size_t chunk_at_ = 0;
  bool in_chunk_ = false;
  std::uint64_t chunk_offset_ = 0;
  std::string chunk_error_;  // the current chunk is damaged: reported after its whole records
  bool done_ = false;
};

}  // namespace uavtrack::recording
