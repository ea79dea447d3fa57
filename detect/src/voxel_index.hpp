#pragma once
// A flat open-addressing hash map from a voxel key (voxel_key::pack) to a 32-bit value, kept
// between images: reset() clears it without freeing, so once it has grown to the scene's size a
// detection run does not reallocate it. Linear probing, at most half full.

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace uavtrack::detect {

class VoxelIndex {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFU;

  // Empties the map and sizes it for up to `expected` keys.
  void reset(std::size_t expected) {
    std::size_t capacity = 64;
    while (capacity < 2 * expected) capacity *= 2;
    if (keys_.size() != capacity) {
      keys_.assign(capacity, kEmpty);
      values_.resize(capacity);
      bits_ = 0;
      while ((std::size_t{1} << bits_) < capacity) ++bits_;
    } else {
      std::fill(keys_.begin(), keys_.end(), kEmpty);
    }
    size_ = 0;
    limit_ = capacity / 2;
  }

  // The value stored for key, after storing `value` when the key was absent (second: stored).
  std::pair<std::uint32_t, bool> insert(std::uint64_t key, std::uint32_t value) {
    if (size_ >= limit_) grow();
    std::size_t i = slot(key);
    while (keys_[i] != kEmpty) {
      if (keys_[i] == key) return {values_[i], false};
      i = (i + 1) & mask();
    }
    keys_[i] = key;
    values_[i] = value;
    ++size_;
    return {value, true};
  }

  // The value stored for key, or kNone.
  std::uint32_t find(std::uint64_t key) const {
    if (keys_.empty()) return kNone;
    for (std::size_t i = slot(key);; i = (i + 1) & mask()) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmpty) return kNone;
    }
  }

  std::size_t size() const { return size_; }

 private:
  // voxel_key::pack uses 63 bits: all ones is never a key.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  std::size_t mask() const { return keys_.size() - 1; }
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> (64 - bits_));  // Fibonacci
  }
  void grow() {
    std::vector<std::uint64_t> keys = std::move(keys_);
    std::vector<std::uint32_t> values = std::move(values_);
    keys_.clear();
    reset(keys.size());  // twice the old capacity
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != kEmpty) insert(keys[i], values[i]);
  }

  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  int bits_ = 0;
  std::size_t size_ = 0, limit_ = 0;
};

}  // namespace uavtrack::detect
