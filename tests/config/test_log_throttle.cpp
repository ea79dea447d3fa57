#include <catch2/catch.hpp>

#include "log_throttle.hpp"

using uavtrack::config::LogThrottle;

TEST_CASE("a repeated event is logged once per period, with the number left out") {
  LogThrottle t(1'000'000'000);
  std::uint64_t left_out = 99;
  CHECK(t.allow(5'000'000'000, left_out));
  CHECK(left_out == 0);
  int logged = 0;
  for (int i = 1; i <= 10'000; ++i) {  // 10,000 events over 2 s
    if (t.allow(5'000'000'000 + i * 200'000LL, left_out)) {
      ++logged;
      CHECK(left_out == 4'999);
    }
  }
  CHECK(logged == 2);  // at 6 s and at 7 s
  CHECK(t.allow(9'000'000'000, left_out));
  CHECK(left_out == 0);
}
