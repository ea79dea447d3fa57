#include <catch2/catch.hpp>
#include <vector>

#include "uavtrack/recording/bag_records.hpp"

using namespace uavtrack::recording;

namespace {
std::vector<std::uint8_t> bytes(std::initializer_list<int> b) {
  std::vector<std::uint8_t> v;
  for (int x : b) v.push_back(static_cast<std::uint8_t>(x));
  return v;
}
}  // namespace

TEST_CASE("a record is header length, fields, data length, data") {
  // A message-data record written by hand: header of two fields "op=\x02" (4+4 bytes) and
  // "conn=\x07\0\0\0" (4+9 bytes), then 3 data bytes.
  const auto rec = bytes({21, 0, 0, 0,                                       // header length 21
                          4,  0, 0, 0, 'o', 'p', '=', 2,                     // field 1
                          9,  0, 0, 0, 'c', 'o', 'n', 'n', '=', 7, 0, 0, 0,  // field 2
                          3,  0, 0, 0, 'a', 'b', 'c'});                      // data
  std::size_t pos = 0;
  BagRecordView r;
  std::string error;
  REQUIRE(next_record(rec, pos, r, error) == RecordStep::record);
  CHECK(pos == rec.size());
  CHECK(r.header.u8("op") == bag_op::message_data);
  CHECK(r.header.u32("conn") == 7u);
  CHECK_FALSE(r.header.u32("op"));  // one byte, not four
  CHECK(std::string(r.data.begin(), r.data.end()) == "abc");
  CHECK(next_record(rec, pos, r, error) == RecordStep::end);

  // The same bytes one short are a cut record, anywhere they are cut.
  for (std::size_t n = 1; n < rec.size(); ++n) {
    std::size_t p = 0;
    CHECK(next_record(std::span(rec).first(n), p, r, error) == RecordStep::cut);
    CHECK(p == 0);
  }
}

TEST_CASE("append_record writes what next_record reads, with times and strings") {
  std::vector<std::uint8_t> out;
  append_record(out,
                {{"op", field_u8(bag_op::chunk_info)},
                 {"chunk_pos", field_u64(0x0102030405060708ULL)},
                 {"start_time", field_time(1'700'000'000'123'456'789)},
                 {"compression", field_str("lz4")}},
                bytes({9, 9}));
  std::size_t pos = 0;
  BagRecordView r;
  std::string error;
  REQUIRE(next_record(out, pos, r, error) == RecordStep::record);
  CHECK(r.header.u64("chunk_pos") == 0x0102030405060708ULL);
  CHECK(r.header.time_ns("start_time") == 1'700'000'000'123'456'789);
  CHECK(r.header.str("compression") == "lz4");
  CHECK(r.data.size() == 2);
}

TEST_CASE("a header field that runs past its header or has no '=' is an error") {
  BagFields f;
  std::string error;
  CHECK_FALSE(parse_bag_fields(bytes({9, 0, 0, 0, 'o', 'p', '=', 2}), f, error));
  CHECK_THAT(error, Catch::Contains("runs past"));
  CHECK_FALSE(parse_bag_fields(bytes({2, 0, 0, 0, 'o', 'p'}), f, error));
  CHECK_THAT(error, Catch::Contains("without '='"));
  CHECK(parse_bag_fields(bytes({}), f, error));
  CHECK(f.fields.empty());
}
