#pragma once
// Writes a ROS 1 bag (format 2.0) that rosbag and its tools read: messages gathered into chunks
// (uncompressed, bz2 or lz4), each chunk followed by its index records, and at close the
// connections and chunk infos with the bag header pointing at them. Memory holds one chunk.

#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/recording/chunk_codec.hpp"

namespace uavtrack::recording {

struct BagTopic {
  std::string topic, type, md5sum, definition;
};

class BagWriter {
 public:
  explicit BagWriter(const std::string& path, ChunkCompression compression = ChunkCompression::none,
                     std::size_t chunk_bytes = 768 * 1024);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  // A connection for topic; returns its id.
  std::uint32_t add_topic(const BagTopic& t);
  // One serialized message received at time_ns.
  void write(std::uint32_t conn, std::int64_t time_ns, std::span<const std::uint8_t> message);
  // Writes the last chunk and the index; false on a write error (error() says so).
  bool close();

 private:
  struct IndexEntry {
    std::int64_t time_ns;
    std::uint32_t offset;
  };
  void flush_chunk();
  void put(std::span<const std::uint8_t> bytes);
  std::vector<std::uint8_t> connection_record(std::uint32_t id) const;

  std::string path_;
  std::FILE* f_ = nullptr;
  ChunkCompression compression_;
  std::size_t chunk_bytes_;
  std::vector<BagTopic> topics_;
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint32_t, std::vector<IndexEntry>> chunk_index_;
  struct ChunkInfo {
    std::uint64_t pos;
    std::int64_t start_ns, end_ns;
    std::map<std::uint32_t, std::uint32_t> counts;
  };
  std::vector<ChunkInfo> chunks_;
  std::int64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::string error_;
  bool closed_ = false;
};

}  // namespace uavtrack::recording
