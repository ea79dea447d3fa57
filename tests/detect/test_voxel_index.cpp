// The flat voxel index of the detectors: every key stored is found with its value, absent keys
// are not, a reset empties it, and it grows past the size it was reset for.
#include <catch2/catch.hpp>
#include <random>
#include <unordered_map>

#include "voxel_index.hpp"
#include "voxel_key.hpp"

using uavtrack::detect::VoxelIndex;
using uavtrack::detect::voxel_key::pack;

TEST_CASE("stored voxel keys are found with their first value, absent ones are not") {
  VoxelIndex index;
  index.reset(4);  // far fewer than inserted: the index grows
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(-300, 300);
  std::unordered_map<std::uint64_t, std::uint32_t> expected;
  for (std::uint32_t i = 0; i < 5000; ++i) {
    const std::uint64_t k = pack(cell(rng), cell(rng), cell(rng) / 10);
    const auto [value, stored] = index.insert(k, i);
    const auto [it, fresh] = expected.try_emplace(k, i);
    CHECK(stored == fresh);
    CHECK(value == it->second);  // a second insert keeps the first value
  }
  CHECK(index.size() == expected.size());
  for (const auto& [k, v] : expected) REQUIRE(index.find(k) == v);
  CHECK(index.find(pack(1000, 1000, 1000)) == VoxelIndex::kNone);
  index.reset(16);
  CHECK(index.size() == 0);
  CHECK(index.find(expected.begin()->first) == VoxelIndex::kNone);
}

TEST_CASE("neighbouring and negative cells are distinct keys") {
  VoxelIndex index;
  index.reset(64);
  std::uint32_t n = 0;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) CHECK(index.insert(pack(x, y, z), n++).second);
  CHECK(index.size() == 27);
  CHECK(index.find(pack(-1, -1, -1)) == 0);
  CHECK(index.find(pack(1, 1, 1)) == 26);
  CHECK(VoxelIndex{}.find(pack(0, 0, 0)) == VoxelIndex::kNone);  // never reset: empty
}
