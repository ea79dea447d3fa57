// --json FILE|-: where the JSON goes, and a file that cannot be written.

#include <catch2/catch.hpp>
#include <string>

#include "file_text.hpp"
#include "json_output.hpp"
#include "temp_dir.hpp"

using uavtrack::config::JsonOutput;
using uavtrack::config::write_json;

TEST_CASE("a JSON file gets the text with one newline at its end, replacing the file") {
  TempDir dir("json-output");
  const JsonOutput out{dir.file("figures.json")};
  CHECK(out.wanted());
  CHECK_FALSE(out.to_stdout());
  std::string error;
  REQUIRE(write_json(out, "{\"a\": 1}", error));
  CHECK(read_file_text(out.path) == "{\"a\": 1}\n");
  REQUIRE(write_json(out, "{\"b\": 2}\n", error));  // already ends in a newline: none added
  CHECK(read_file_text(out.path) == "{\"b\": 2}\n");
  REQUIRE(write_json(out, "", error));  // no detections: an empty JSON Lines file
  CHECK(read_file_text(out.path).empty());
  CHECK(error.empty());
}

TEST_CASE("a JSON file that cannot be written is named, and no --json writes nothing") {
  TempDir dir("json-output");
  std::string error;
  CHECK_FALSE(write_json(JsonOutput{dir.file("no-such-folder/figures.json")}, "{}", error));
  CHECK(error.find("--json " + dir.file("no-such-folder/figures.json") + ": cannot write") == 0);
  error.clear();
  const JsonOutput none;
  CHECK_FALSE(none.wanted());
  CHECK(write_json(none, "{}", error));
  CHECK(error.empty());
  CHECK(JsonOutput{"-"}.to_stdout());
}
