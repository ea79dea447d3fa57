#include <catch2/catch.hpp>
#include <limits>

#include "uavtrack/core/config_error.hpp"

using namespace uavtrack::core;

TEST_CASE("check_range accepts the bounds and rejects outside, NaN and inf") {
  ConfigErrors e;
  check_range(e, "a", 1.0, 1.0, 2.0);
  check_range(e, "b", 2.0, 1.0, 2.0);
  check_range(e, "n", 3, 1, 3);
  CHECK(e.empty());
  check_range(e, "c", 2.5, 1.0, 2.0);
  check_range(e, "d", std::numeric_limits<double>::quiet_NaN(), 1.0, 2.0);
  check_range(e, "e", std::numeric_limits<double>::infinity(), 1.0, 2.0);
  check_range(e, "m", 0, 1, 3);
  REQUIRE(e.size() == 4);
  CHECK(e[0].message() == "c = 2.5 is out of range; allowed: [1, 2]");
  CHECK(e[1].parameter == "d");
  CHECK(e[3].message() == "m = 0 is out of range; allowed: [1, 3] (integer)");
  CHECK(describe(e).find('\n') != std::string::npos);
  CHECK(describe({}).empty());
}
