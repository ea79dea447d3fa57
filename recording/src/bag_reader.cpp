#include "uavtrack/recording/bag_reader.hpp"

#include <algorithm>

#include "uavtrack/driver/byte_io.hpp"

namespace uavtrack::recording {

using driver::load_le;

namespace {
// A chunk left open by a crash has no size; this much of the rest of the file is tried.
constexpr std::size_t kUnfinishedChunkLimit = 16u << 20;
// No bag record header is anywhere near this long: a larger one is damage, not a big header.
constexpr std::uint32_t kMaxHeaderLength = 1u << 20;
// Recorders close a chunk at about 768 KiB (rosbag's default); a chunk this large is damage, and
// decompressing it would take the memory a streamed reader must not.
constexpr std::uint32_t kMaxChunkSize = 256u << 20;
}  // namespace

BagReader::BagReader(ByteStream& in, std::string name) : in_(in), name_(std::move(name)) {}

bool BagReader::fail(std::uint64_t offset, const std::string& what) {
  error_ = name_ + ": byte " + std::to_string(offset) + ": " + what;
  done_ = true;
  return false;
}

double BagReader::progress() const {
  return in_.size() > 0 ? static_cast<double>(in_.offset()) / static_cast<double>(in_.size()) : 0.0;
}

bool BagReader::open() {
  std::array<std::uint8_t, kBagVersionLine.size()> line{};
  if (!in_.read_exact(line) ||
      std::string_view(reinterpret_cast<const char*>(line.data()), line.size()) != kBagVersionLine)
    return fail(0, "not a ROS 1 bag of format 2.0 (no '#ROSBAG V2.0' line)");
  std::uint64_t at = 0;
  std::string why;
  const Read r = read_top_record(at, why);
  if (r != Read::record || fields_.u8("op") != bag_op::bag_header)
    return fail(at, r == Read::cut ? "the bag header record is cut short: " + why
                                   : "the first record is not a bag header (op 0x03)");
  index_pos_ = fields_.u64("index_pos").value_or(0);
  data_start_ = in_.offset();
  return true;
}

bool BagReader::read_index(BagIndex& out) {
  if (!indexed()) return false;
  const std::uint64_t resume = in_.offset();
  if (!in_.seek(index_pos_)) return fail(index_pos_, "cannot seek to the index");
  for (;;) {
    std::uint64_t at = 0;
    std::string why;
    const Read r = read_top_record(at, why);
    if (r == Read::end) break;
    if (r != Read::record) {
      // A damaged index is not fatal: the data is read front to back anyway.
      connections_.clear();
      out = BagIndex{};
      index_pos_ = 0;
      in_.seek(resume);
      return false;
    }
    const auto op = fields_.u8("op");
    if (op == bag_op::connection) {
      add_connection(fields_, data_);
    } else if (op == bag_op::chunk_info) {
      ++out.chunks;
      const auto start = fields_.time_ns("start_time");
      const auto end = fields_.time_ns("end_time");
      if (start && (out.start_ns == 0 || *start < out.start_ns)) out.start_ns = *start;
      if (end && *end > out.end_ns) out.end_ns = *end;
      for (std::size_t i = 0; i + 8 <= data_.size(); i += 8)
        out.messages[load_le<std::uint32_t>(data_.data() + i)] +=
            load_le<std::uint32_t>(data_.data() + i + 4);
    }
  }
  in_.seek(resume);
  return true;
}

BagReader::Read BagReader::read_top_record(std::uint64_t& offset, std::string& why) {
  offset = in_.offset();
  fields_.fields.clear();  // its views point into header_, which the next resize may move
  std::array<std::uint8_t, 4> len{};
  const std::size_t got = in_.read(len);
  if (got == 0) return Read::end;
  if (got < 4) {
    why = "the file ends inside a record's header length";
    return Read::cut;
  }
  const std::uint32_t header_len = load_le<std::uint32_t>(len.data());
  if (header_len > kMaxHeaderLength) {
    why = "a record header of " + std::to_string(header_len) + " bytes (not a record)";
    return Read::bad;
  }
  header_.resize(header_len);
  if (!in_.read_exact(header_)) {
    why = "the file ends inside a record header of " + std::to_string(header_len) + " bytes";
    return Read::cut;
  }
  if (!parse_bag_fields(header_, fields_, why)) return Read::bad;
  if (in_.read(len) < 4) {
    why = "the file ends before the record's data length";
    data_.clear();
    return Read::cut;
  }
  const std::uint32_t data_len = load_le<std::uint32_t>(len.data());
  data_len_ = data_len;
  const std::uint64_t left = in_.size() - std::min(in_.size(), in_.offset());
  data_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(data_len, left)));
  const std::size_t n = in_.read(data_);
  data_.resize(n);
  ++counters_.records;
  if (n < data_len) {
    why = "the file ends after " + std::to_string(n) + " of the record's " +
          std::to_string(data_len) + " data bytes";
    return Read::cut;
  }
  return Read::record;
}

void BagReader::add_connection(const BagFields& header, std::span<const std::uint8_t> data) {
  BagConnection c;
  c.id = header.u32("conn").value_or(0);
  c.topic = header.str("topic").value_or("");
  BagFields f;
  std::string ignored;
  if (parse_bag_fields(data, f, ignored)) {
    c.type = f.str("type").value_or("");
    c.md5sum = f.str("md5sum").value_or("");
    c.definition = f.str("message_definition").value_or("");
    c.callerid = f.str("callerid").value_or("");
    c.latching = f.str("latching").value_or("0") == "1";
    if (c.topic.empty()) c.topic = f.str("topic").value_or("");
  }
  connections_[c.id] = std::move(c);
}

bool BagReader::begin_chunk(std::uint64_t offset, bool cut) {
  const std::string name = fields_.str("compression").value_or("none");
  const ChunkCompression comp = chunk_compression(name);
  if (comp == ChunkCompression::unknown)
    return fail(offset, "a chunk compressed with '" + name + "' (known: none, bz2, lz4)");
  ++counters_.chunks[static_cast<std::size_t>(comp)];
  const std::uint32_t size = fields_.u32("size").value_or(0);
  if (size > kMaxChunkSize)
    return fail(offset, "a chunk of " + std::to_string(size) +
                            " bytes (more than 256 MiB: not a "
                            "chunk a recorder writes)");
  chunk_offset_ = offset;
  chunk_error_.clear();
  if (!cut && size == 0 && data_.empty() && in_.offset() < in_.size()) {
    // The recorder died while writing this chunk (it fills in the sizes when it closes one).
    counters_.unfinished_chunk = true;
    const std::string note = "a chunk the recorder never closed (the recording stopped here)";
    if (comp == ChunkCompression::none) return true;  // its records follow as they are
    data_.resize(static_cast<std::size_t>(
        std::min<std::uint64_t>(kUnfinishedChunkLimit, in_.size() - in_.offset())));
    data_.resize(in_.read(data_));
    decompress_chunk(comp, data_, kUnfinishedChunkLimit, chunk_);
    chunk_error_ = note + "; " + std::to_string(chunk_.size()) + " bytes of it decode";
  } else {
    Decompressed d;
    if (comp == ChunkCompression::none) {
      // Already the chunk's records: taken over, not copied.
      d.complete = data_.size() == size;
      d.error = d.complete ? "" : "it holds " + std::to_string(data_.size()) + " bytes";
      chunk_.swap(data_);
    } else {
      d = decompress_chunk(comp, data_, size, chunk_);
    }
    if (cut)
      chunk_error_ = "the chunk is cut short: the file ends after " + std::to_string(data_.size()) +
                     " of its " + std::to_string(data_len_) + " " + to_string(comp) + " bytes";
    else if (!d.complete)
      chunk_error_ = "a damaged " + std::string(to_string(comp)) + " chunk: " + d.error;
  }
  in_chunk_ = true;
  chunk_at_ = 0;
  return true;
}

BagReader::Next BagReader::next(BagMessage& m) {
  while (!done_) {
    if (in_chunk_) {
      BagRecordView r;
      std::string why;
      const RecordStep s = next_record(chunk_, chunk_at_, r, why);
      if (s == RecordStep::record) {
        const auto op = r.header.u8("op");
        if (op == bag_op::connection) {
          add_connection(r.header, r.data);
        } else if (op == bag_op::message_data) {
          ++counters_.messages;
          m.conn = r.header.u32("conn").value_or(0);
          m.time_ns = r.header.time_ns("time").value_or(0);
          m.data = r.data;
          m.offset = chunk_offset_;
          return Next::message;
        }
        continue;
      }
      in_chunk_ = false;
      if (!chunk_error_.empty()) {
        fail(chunk_offset_, chunk_error_);
        return Next::error;
      }
      if (s == RecordStep::cut) {
        fail(chunk_offset_, "a record inside the chunk runs past the chunk's end");
        return Next::error;
      }
      if (s == RecordStep::bad) {
        fail(chunk_offset_, "a record inside the chunk: " + why);
        return Next::error;
      }
      continue;
    }
    if (indexed() && in_.offset() >= index_pos_) break;  // the rest is the index
    std::uint64_t at = 0;
    std::string why;
    const Read r = read_top_record(at, why);
    if (r == Read::end) {
      if (index_pos_ > 0 && !indexed())
        fail(at, "the file ends here, before the index its header places at byte " +
                     std::to_string(index_pos_) + " (the bag is cut short)");
      break;
    }
    if (r == Read::bad) {
      fail(at, why);
      return Next::error;
    }
    const auto op = fields_.u8("op");
    if (r == Read::cut) {
      if (op == bag_op::chunk) {
        if (!begin_chunk(at, true)) return Next::error;
        continue;  // the whole records before the cut are used, then the error
      }
      fail(at, why);
      return Next::error;
    }
    if (op == bag_op::chunk) {
      if (!begin_chunk(at, false)) return Next::error;
    } else if (op == bag_op::connection) {
      add_connection(fields_, data_);
    } else if (op == bag_op::message_data) {
      ++counters_.messages;
      m.conn = fields_.u32("conn").value_or(0);
      m.time_ns = fields_.time_ns("time").value_or(0);
      m.data = data_;
      m.offset = at;
      return Next::message;
    }
  }
  done_ = true;
  return error_.empty() ? Next::end : Next::error;
}

}  // namespace uavtrack::recording
