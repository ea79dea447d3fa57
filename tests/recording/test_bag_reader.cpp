// The bag reader on bags built record by record in memory (the format: bag_records.hpp).
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "uavtrack/recording/bag_reader.hpp"
#include "uavtrack/recording/bag_records.hpp"
#include "uavtrack/recording/byte_stream.hpp"
#include "uavtrack/recording/chunk_codec.hpp"

using namespace uavtrack::recording;

namespace {

using Fields = std::vector<std::pair<std::string, std::vector<std::uint8_t>>>;

std::vector<std::uint8_t> start(std::uint64_t index_pos = 0) {
  std::vector<std::uint8_t> b(kBagVersionLine.begin(), kBagVersionLine.end());
  append_record(b, {{"op", field_u8(bag_op::bag_header)}, {"index_pos", field_u64(index_pos)}},
                std::vector<std::uint8_t>(16, ' '));
  return b;
}

// A connection record for /t of type a/B (its data: the connection header's fields).
void connection(std::vector<std::uint8_t>& b) {
  std::vector<std::uint8_t> fields;
  append_record(fields,
                {{"type", field_str("a/B")},
                 {"md5sum", field_str("*")},
                 {"message_definition", field_str("uint8 x\n")}},
                {});
  const std::vector<std::uint8_t> data(fields.begin() + 4, fields.end() - 4);
  append_record(
      b, {{"op", field_u8(bag_op::connection)}, {"conn", field_u32(3)}, {"topic", field_str("/t")}},
      data);
}

void message(std::vector<std::uint8_t>& b, std::uint8_t x, std::int64_t t) {
  append_record(
      b, {{"op", field_u8(bag_op::message_data)}, {"conn", field_u32(3)}, {"time", field_time(t)}},
      std::vector<std::uint8_t>{x});
}

struct Read {
  std::vector<int> values;
  std::vector<std::int64_t> times;
  std::string error;
  std::size_t connections = 0;
};

Read read(std::vector<std::uint8_t> bytes) {
  MemoryByteStream in(std::move(bytes));
  BagReader r(in, "m.bag");
  Read out;
  if (!r.open()) {
    out.error = r.error();
    return out;
  }
  BagMessage m;
  BagReader::Next n;
  while ((n = r.next(m)) == BagReader::Next::message) {
    out.values.push_back(m.data[0]);
    out.times.push_back(m.time_ns);
  }
  out.error = r.error();
  out.connections = r.connections().size();
  if (n == BagReader::Next::end) CHECK(out.error.empty());
  return out;
}

}  // namespace

TEST_CASE("records outside chunks: a connection, then its messages") {
  auto b = start();
  connection(b);
  message(b, 7, 1'000'000'001);
  message(b, 8, 1'000'000'002);
  const Read r = read(b);
  CHECK(r.error.empty());
  CHECK(r.connections == 1);
  CHECK(r.values == std::vector<int>{7, 8});
  CHECK(r.times == std::vector<std::int64_t>{1'000'000'001, 1'000'000'002});
}

TEST_CASE("chunks of every compression hold the same records") {
  for (const ChunkCompression c :
       {ChunkCompression::none, ChunkCompression::bz2, ChunkCompression::lz4}) {
    INFO(to_string(c));
    std::vector<std::uint8_t> inner;
    connection(inner);
    for (int i = 0; i < 100; ++i) message(inner, static_cast<std::uint8_t>(i), 5'000'000'000 + i);
    auto b = start();
    append_record(b,
                  {{"op", field_u8(bag_op::chunk)},
                   {"compression", field_str(to_string(c))},
                   {"size", field_u32(static_cast<std::uint32_t>(inner.size()))}},
                  compress_chunk(c, inner));
    const Read r = read(b);
    CHECK(r.error.empty());
    REQUIRE(r.values.size() == 100);
    CHECK(r.values[99] == 99);
  }
}

TEST_CASE("damage in a bag's records is named with the byte where it starts") {
  auto b = start();
  const std::size_t chunk_at = b.size();
  std::vector<std::uint8_t> inner;
  connection(inner);
  message(inner, 1, 1);
  append_record(b,
                {{"op", field_u8(bag_op::chunk)},
                 {"compression", field_str("zstd")},
                 {"size", field_u32(static_cast<std::uint32_t>(inner.size()))}},
                inner);
  CHECK_THAT(read(b).error, Catch::Contains("m.bag: byte " + std::to_string(chunk_at)) &&
                                Catch::Contains("'zstd'"));

  b = start();
  append_record(b,
                {{"op", field_u8(bag_op::chunk)},
                 {"compression", field_str("lz4")},
                 {"size", field_u32(1u << 30)}},
                inner);
  CHECK_THAT(read(b).error, Catch::Contains("more than 256 MiB"));

  // A record header that says it is long and is cut at once: one error, nothing read from the
  // header fields of the record before it.
  b = start();
  connection(b);
  const std::size_t cut_at = b.size();
  for (const int x : std::vector<int>{0x00, 0x10, 0x00, 0x00, 'o', 'p'})
    b.push_back(static_cast<std::uint8_t>(x));
  const Read cut = read(b);
  CHECK(cut.connections == 1);
  CHECK_THAT(cut.error, Catch::Contains("byte " + std::to_string(cut_at)) &&
                            Catch::Contains("ends inside a record header of 4096 bytes"));

  b = std::vector<std::uint8_t>{'#', 'R', 'O', 'S'};
  CHECK_THAT(read(b).error, Catch::Contains("m.bag: byte 0") && Catch::Contains("2.0"));
  // The header says an index follows at byte 5000; the bag ends before it.
  const Read early = read(start(5000));
  CHECK_THAT(early.error, Catch::Contains("before the index") && Catch::Contains("cut short"));
}
