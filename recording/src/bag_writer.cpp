#include "uavtrack/recording/bag_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "uavtrack/recording/bag_records.hpp"

namespace uavtrack::recording {

namespace {
constexpr std::size_t kBagHeaderRecordSize = 4096;  // room to rewrite it in place at close

std::vector<std::uint8_t> bag_header(std::uint64_t index_pos, std::uint32_t conns,
                                     std::uint32_t chunks) {
  std::vector<std::uint8_t> rec;
  const std::vector<std::pair<std::string, std::vector<std::uint8_t>>> fields{
      {"op", field_u8(bag_op::bag_header)},
      {"index_pos", field_u64(index_pos)},
      {"conn_count", field_u32(conns)},
      {"chunk_count", field_u32(chunks)}};
  append_record(rec, fields, {});
  // Pad the data with spaces so that the record is always kBagHeaderRecordSize bytes long.
  const std::size_t pad = kBagHeaderRecordSize - rec.size();
  rec.clear();
  const std::vector<std::uint8_t> spaces(pad, ' ');
  append_record(rec, fields, spaces);
  return rec;
}
}  // namespace

BagWriter::BagWriter(const std::string& path, ChunkCompression compression, std::size_t chunk_bytes)
    : path_(path), compression_(compression), chunk_bytes_(chunk_bytes) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) {
    error_ = path + ": cannot be written (" + std::strerror(errno) + ")";
    return;
  }
  put(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(kBagVersionLine.data()),
                                    kBagVersionLine.size()));
  put(bag_header(0, 0, 0));
}

BagWriter::~BagWriter() { close(); }

void BagWriter::put(std::span<const std::uint8_t> bytes) {
  if (f_ == nullptr || !error_.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), f_) != bytes.size())
    error_ = path_ + ": write failed (" + std::strerror(errno) + ")";
}

std::uint32_t BagWriter::add_topic(const BagTopic& t) {
  topics_.push_back(t);
  return static_cast<std::uint32_t>(topics_.size() - 1);
}

std::vector<std::uint8_t> BagWriter::connection_record(std::uint32_t id) const {
  const BagTopic& t = topics_[id];
  std::vector<std::uint8_t> data;
  // The connection header: fields laid out like a record header, without the length prefix.
  std::vector<std::uint8_t> tmp;
  append_record(tmp,
                {{"topic", field_str(t.topic)},
                 {"type", field_str(t.type)},
                 {"md5sum", field_str(t.md5sum)},
                 {"message_definition", field_str(t.definition)}},
                {});
  data.assign(tmp.begin() + 4, tmp.end() - 4);  // drop the header length and the empty data
  std::vector<std::uint8_t> rec;
  append_record(rec,
                {{"op", field_u8(bag_op::connection)},
                 {"conn", field_u32(id)},
                 {"topic", field_str(t.topic)}},
                data);
  return rec;
}

void BagWriter::write(std::uint32_t conn, std::int64_t time_ns,
                      std::span<const std::uint8_t> message) {
  if (f_ == nullptr || closed_ || conn >= topics_.size()) return;
  if (chunk_.empty()) chunk_start_ns_ = chunk_end_ns_ = time_ns;
  if (!chunk_index_.count(conn)) {
    const auto rec = connection_record(conn);
    chunk_.insert(chunk_.end(), rec.begin(), rec.end());
  }
  chunk_index_[conn].push_back({time_ns, static_cast<std::uint32_t>(chunk_.size())});
  append_record(chunk_,
                {{"op", field_u8(bag_op::message_data)},
                 {"conn", field_u32(conn)},
                 {"time", field_time(time_ns)}},
                message);
  chunk_start_ns_ = std::min(chunk_start_ns_, time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, time_ns);
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

void BagWriter::flush_chunk() {
  if (chunk_.empty() || f_ == nullptr) return;
  ChunkInfo info{static_cast<std::uint64_t>(std::ftell(f_)), chunk_start_ns_, chunk_end_ns_, {}};
  const std::vector<std::uint8_t> body = compress_chunk(compression_, chunk_);
  std::vector<std::uint8_t> rec;
  append_record(rec,
                {{"op", field_u8(bag_op::chunk)},
                 {"compression", field_str(to_string(compression_))},
                 {"size", field_u32(static_cast<std::uint32_t>(chunk_.size()))}},
                body);
  for (const auto& [conn, entries] : chunk_index_) {
    std::vector<std::uint8_t> data;
    for (const IndexEntry& e : entries) {
      const auto t = field_time(e.time_ns);
      data.insert(data.end(), t.begin(), t.end());
      const auto o = field_u32(e.offset);
      data.insert(data.end(), o.begin(), o.end());
    }
    append_record(rec,
                  {{"op", field_u8(bag_op::index_data)},
                   {"ver", field_u32(1)},
                   {"conn", field_u32(conn)},
                   {"count", field_u32(static_cast<std::uint32_t>(entries.size()))}},
                  data);
    info.counts[conn] = static_cast<std::uint32_t>(entries.size());
  }
  put(rec);
  chunks_.push_back(std::move(info));
  chunk_.clear();
  chunk_index_.clear();
}

bool BagWriter::close() {
  if (f_ == nullptr || closed_) return error_.empty();
  closed_ = true;
  flush_chunk();
  const auto index_pos = static_cast<std::uint64_t>(std::ftell(f_));
  for (std::uint32_t id = 0; id < topics_.size(); ++id) put(connection_record(id));
  for (const ChunkInfo& c : chunks_) {
    std::vector<std::uint8_t> data, rec;
    for (const auto& [conn, n] : c.counts) {
      const auto a = field_u32(conn), b = field_u32(n);
      data.insert(data.end(), a.begin(), a.end());
      data.insert(data.end(), b.begin(), b.end());
    }
    append_record(rec,
                  {{"op", field_u8(bag_op::chunk_info)},
                   {"ver", field_u32(1)},
                   {"chunk_pos", field_u64(c.pos)},
                   {"start_time", field_time(c.start_ns)},
                   {"end_time", field_time(c.end_ns)},
                   {"count", field_u32(static_cast<std::uint32_t>(c.counts.size()))}},
                  data);
    put(rec);
  }
  if (std::fseek(f_, static_cast<long>(kBagVersionLine.size()), SEEK_SET) == 0)
    put(bag_header(index_pos, static_cast<std::uint32_t>(topics_.size()),
                   static_cast<std::uint32_t>(chunks_.size())));
  if (std::fclose(f_) != 0 && error_.empty()) error_ = path_ + ": close failed";
  f_ = nullptr;
  return error_.empty();
}

}  // namespace uavtrack::recording
