#include "uavtrack/driver/bench/decode_bench.hpp"

#include <catch2/catch.hpp>

using namespace uavtrack::driver::bench;

TEST_CASE("decode benchmark decodes what it says", "[driver][bench]") {
  const DecodeBenchResult r = bench_decode(2000);
  CHECK(r.packets == 2000);
  CHECK(r.points == 2000 * 96);
  CHECK(r.seconds > 0.0);
  CHECK(r.packets_per_second > 0.0);
  CHECK(r.ns_per_packet == Approx(1e9 / r.packets_per_second));
  CHECK(bench_decode_packets_per_second(100) > 0.0);
}
