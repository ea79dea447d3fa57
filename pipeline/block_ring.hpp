#pragma once
// The point blocks from the ingest thread to the tracker thread: a single-producer single-consumer
// ring of block pointers, and a second one carrying each block back once the tracker has read it.
// A ring of blocks by value cycles through all of its slots (4,096 blocks, 9.5 MB), so every copy
// into it wrote memory last touched 1.6 s before, out of every cache. Here only as many blocks
// circulate as have ever waited at once: made when first needed, up to the capacity, and reused
// while they are still warm.

#include <algorithm>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstddef>
#include <memory>
#include <vector>

#include "point_block.hpp"

namespace uavtrack::pipeline {

class BlockRing {
 public:
  explicit BlockRing(std::size_t capacity) : capacity_(capacity), full_(capacity), free_(capacity) {
    blocks_.reserve(capacity);
  }

  // Producer: a copy of `block` (its points up to count) queued for the consumer; false when all
  // `capacity` blocks are queued or being read.
  bool push(const PointBlock& block) {
    PointBlock* b = nullptr;
    if (!free_.pop(b)) {
      if (blocks_.size() == capacity_) return false;
      blocks_.push_back(std::make_unique<PointBlock>());
      b = blocks_.back().get();
    }
    b->arrival_ns = block.arrival_ns;
    b->count = block.count;
    std::copy_n(block.points.begin(), block.count, b->points.begin());
    full_.push(b);  // cannot fail: at most capacity blocks exist
    return true;
  }

  // Consumer: f(block) on the oldest queued block, which then goes back to the producer; false
  // when none is queued.
  template <typename F>
  bool consume_one(F&& f) {
    PointBlock* b = nullptr;
    if (!full_.pop(b)) return false;
    f(static_cast<const PointBlock&>(*b));
    free_.push(b);
    return true;
  }

  // Blocks queued and not yet consumed (either thread; a lower bound for the producer).
  std::size_t read_available() const { return full_.read_available(); }
  // Blocks made so far (producer): the most that were ever queued or being read at once.
  std::size_t blocks_made() const { return blocks_.size(); }

 private:
  std::size_t capacity_;
  boost::lockfree::spsc_queue<PointBlock*> full_;    // producer -> consumer
  boost::lockfree::spsc_queue<PointBlock*> free_;    // consumer -> producer
  std::vector<std::unique_ptr<PointBlock>> blocks_;  // producer only; outlives both threads' use
};

}  // namespace uavtrack::pipeline
