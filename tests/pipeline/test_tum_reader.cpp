#include <catch2/catch.hpp>
#include <fstream>

#include "temp_dir.hpp"
#include "tum_reader.hpp"

using namespace uavtrack;

TEST_CASE("seconds parse to integer nanoseconds exactly") {
  core::TimeNs t = 0;
  REQUIRE(pipeline::parse_seconds_ns("1767225600.123456789", t));
  CHECK(t == 1'767'225'600'123'456'789LL);
  REQUIRE(pipeline::parse_seconds_ns("2.5", t));
  CHECK(t == 2'500'000'000LL);
  REQUIRE(pipeline::parse_seconds_ns("-0.01", t));
  CHECK(t == -10'000'000LL);
  REQUIRE(pipeline::parse_seconds_ns("3", t));
  CHECK(t == 3'000'000'000LL);
  CHECK_FALSE(pipeline::parse_seconds_ns("1e3", t));
  CHECK_FALSE(pipeline::parse_seconds_ns("", t));
  CHECK_FALSE(pipeline::parse_seconds_ns("abc", t));
}

TEST_CASE("a TUM file reads sorted, skipping comments, a bad line is named") {
  TempDir dir("tum");
  {
    std::ofstream f(dir.file("a.tum"));
    f << "# t x y z qx qy qz qw\n1.02 1 2 3 0 0 0 1\n\n1.01 4 5 6 0 0 0 1\n";
  }
  const auto t = pipeline::read_tum(dir.file("a.tum"));
  REQUIRE(t.error.empty());
  REQUIRE(t.poses.size() == 2);
  CHECK(t.poses[0].t_ns == 1'010'000'000);
  CHECK(t.poses[0].p.x() == 4.0);
  {
    std::ofstream f(dir.file("bad.tum"));
    f << "1.0 1 2 3 0 0 0 1\n1.1 1 2\n";
  }
  const auto bad = pipeline::read_tum(dir.file("bad.tum"));
  CHECK_THAT(bad.error, Catch::Contains("bad.tum:2") && Catch::Contains("t x y z qx qy qz qw"));
  CHECK(bad.poses.empty());
  CHECK_THAT(pipeline::read_tum(dir.file("none.tum")).error, Catch::Contains("none.tum"));
}
