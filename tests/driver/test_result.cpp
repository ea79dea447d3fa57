#include "uavtrack/driver/result.hpp"

#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <variant>

using uavtrack::driver::DecodeError;
using uavtrack::driver::EncodeError;
using uavtrack::driver::Result;

TEST_CASE("Result holds a value or a reason", "[driver][result]") {
  const Result<int> ok = 42;
  REQUIRE(ok.has_value());
  REQUIRE(static_cast<bool>(ok));
  CHECK(*ok == 42);
  CHECK(ok.value() == 42);
  CHECK_THROWS_AS(ok.error(), std::bad_variant_access);

  const Result<int> bad = DecodeError::bad_sof;
  REQUIRE_FALSE(bad.has_value());
  CHECK(bad.error() == DecodeError::bad_sof);
  CHECK_THROWS_AS(bad.value(), std::bad_variant_access);

  const Result<std::string, EncodeError> text = std::string("frame");
  CHECK(text->size() == 5);
  const Result<std::string, EncodeError> refused = EncodeError::buffer_too_small;
  CHECK(refused.error() == EncodeError::buffer_too_small);
}

TEST_CASE("every error has a distinct name", "[driver][result]") {
  std::set<std::string> names;
  const DecodeError decode_errors[] = {
      DecodeError::truncated,          DecodeError::bad_sof,
      DecodeError::bad_version,        DecodeError::bad_header_crc,
      DecodeError::bad_frame_crc,      DecodeError::length_mismatch,
      DecodeError::unknown_type,       DecodeError::unknown_command,
      DecodeError::unexpected_command, DecodeError::bad_payload_size,
      DecodeError::bad_value,          DecodeError::unknown_timestamp_type,
      DecodeError::bad_timestamp,      DecodeError::wrong_data_type,
      DecodeError::output_too_small,
  };
  for (DecodeError e : decode_errors) {
    const auto name = to_string(e);
    CHECK_FALSE(name.empty());
    CHECK(name != "unknown decode error");
    names.emplace(name);
  }
  CHECK(names.size() == std::size(decode_errors));
  CHECK(to_string(static_cast<DecodeError>(255)) == "unknown decode error");

  names.clear();
  const EncodeError encode_errors[] = {
      EncodeError::buffer_too_small,   EncodeError::payload_too_large, EncodeError::bad_point_count,
      EncodeError::value_out_of_range, EncodeError::wrong_data_type,   EncodeError::bad_time,
  };
  for (EncodeError e : encode_errors) {
    CHECK(to_string(e) != "unknown encode error");
    names.emplace(to_string(e));
  }
  CHECK(names.size() == std::size(encode_errors));
  CHECK(to_string(static_cast<EncodeError>(255)) == "unknown encode error");
}
