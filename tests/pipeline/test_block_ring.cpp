// The ring of point blocks between the ingest and the tracker thread: blocks come out in order with
// their points, no more than the capacity are queued, a block read goes back and is used again
// (only as many blocks are made as ever waited at once), and so between two threads.
#include <catch2/catch.hpp>
#include <cstdint>
#include <thread>

#include "block_ring.hpp"

using uavtrack::pipeline::BlockRing;
using uavtrack::pipeline::PointBlock;

namespace {
PointBlock block(std::int64_t n) {
  PointBlock b;
  b.arrival_ns = n;
  b.count = static_cast<std::uint32_t>(1 + n % static_cast<std::int64_t>(b.points.size()));
  for (std::uint32_t i = 0; i < b.count; ++i) b.points[i].t_ns = n * 1000 + i;
  return b;
}

bool same_as_block(const PointBlock& b, std::int64_t n) {
  const PointBlock want = block(n);
  if (b.arrival_ns != want.arrival_ns || b.count != want.count) return false;
  for (std::uint32_t i = 0; i < b.count; ++i)
    if (b.points[i].t_ns != want.points[i].t_ns) return false;
  return true;
}
}  // namespace

TEST_CASE("blocks come out in order with their points, at most capacity of them queued") {
  BlockRing ring(4);
  for (std::int64_t n = 0; n < 4; ++n) REQUIRE(ring.push(block(n)));
  CHECK_FALSE(ring.push(block(99)));  // full: the block is not queued
  CHECK(ring.read_available() == 4);
  std::int64_t next = 0;
  REQUIRE(ring.consume_one([&](const PointBlock& b) { CHECK(same_as_block(b, next++)); }));
  REQUIRE(ring.push(block(4)));  // the block read is free again
  while (ring.consume_one([&](const PointBlock& b) { CHECK(same_as_block(b, next++)); })) {
  }
  CHECK(next == 5);
  CHECK(ring.read_available() == 0);
  CHECK(ring.blocks_made() == 4);
  CHECK_FALSE(ring.consume_one([](const PointBlock&) { FAIL("an empty ring gave a block"); }));
}

TEST_CASE("a consumer that keeps up reuses one block, a backlog makes as many as wait") {
  BlockRing ring(4096);
  for (std::int64_t n = 0; n < 1000; ++n) {
    REQUIRE(ring.push(block(n)));
    REQUIRE(ring.consume_one([&](const PointBlock& b) { REQUIRE(same_as_block(b, n)); }));
  }
  CHECK(ring.blocks_made() == 1);
  for (std::int64_t n = 0; n < 30; ++n) REQUIRE(ring.push(block(n)));
  CHECK(ring.blocks_made() == 30);
  while (ring.consume_one([](const PointBlock&) {})) {
  }
  for (std::int64_t n = 0; n < 30; ++n) REQUIRE(ring.push(block(n)));
  CHECK(ring.blocks_made() == 30);  // the backlog's blocks came back and serve again
}

TEST_CASE("between two threads every block arrives once, in order, with its points") {
  constexpr std::int64_t kBlocks = 200000;
  BlockRing ring(64);
  std::thread producer([&] {
    for (std::int64_t n = 0; n < kBlocks; ++n)
      while (!ring.push(block(n))) std::this_thread::yield();
  });
  std::int64_t next = 0;
  bool in_order = true;
  while (next < kBlocks)
    if (!ring.consume_one(
            [&](const PointBlock& b) { in_order = in_order && same_as_block(b, next++); }))
      std::this_thread::yield();
  producer.join();
  CHECK(in_order);
  CHECK(next == kBlocks);
  CHECK(ring.blocks_made() <= 64);
}
