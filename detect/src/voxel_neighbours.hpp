#pragma once
// The pairs of 26-neighbouring voxels, each pair once, found by one sweep over the voxels sorted
// by key: sequential reads instead of a hash lookup of each voxel's 13 forward neighbours, most of
// which miss. A key of voxel_key::pack keeps a column (x, y) contiguous and ordered by z, so the
// neighbours of a voxel in a column ahead lie in one short run that moves forward with the voxel.

#include <array>
#include <boost/sort/spreadsort/integer_sort.hpp>
#include <cstdint>
#include <vector>

namespace uavtrack::detect {

struct KeyedVoxel {
  std::uint64_t key = 0;  // voxel_key::pack of its cell
  std::uint32_t voxel = 0;
};

// Sorts `voxels` by key (the keys are unique) and calls pair(a, b) once for every two voxels
// whose cells differ by at most one in each axis. Assumes cells within +-(2^20 - 1) per axis, so
// that a neighbour's key is the key plus a constant (a detection image's points are within
// RangeImageConfig::max_range_m, at most 1000 m, and voxels of at least 0.05 m: 20,000 cells).
template <typename Pair>
void for_each_neighbour_pair(std::vector<KeyedVoxel>& voxels, Pair&& pair) {
  boost::sort::spreadsort::integer_sort(
      voxels.begin(), voxels.end(),
      [](const KeyedVoxel& v, unsigned shift) { return v.key >> shift; },
      [](const KeyedVoxel& a, const KeyedVoxel& b) { return a.key < b.key; });
  constexpr std::uint64_t kY = std::uint64_t{1} << 21, kX = std::uint64_t{1} << 42;
  // The columns ahead of (x, y) in key order: (x, y+1), (x+1, y-1), (x+1, y), (x+1, y+1); in each
  // the voxels at z-1, z, z+1. In its own column, the voxel at z+1 follows it directly.
  constexpr std::array<std::uint64_t, 4> kAhead{kY, kX - kY, kX, kX + kY};
  std::array<std::size_t, 4> first{};  // per column ahead: no voxel before it is still wanted
  const std::size_t n = voxels.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t key = voxels[i].key;
    if (i + 1 < n && voxels[i + 1].key == key + 1) pair(voxels[i].voxel, voxels[i + 1].voxel);
    for (std::size_t c = 0; c < kAhead.size(); ++c) {
      const std::uint64_t below = key + kAhead[c] - 1;  // the cell at z-1 in that column
      std::size_t& j = first[c];
      while (j < n && voxels[j].key < below) ++j;
      for (std::size_t m = j; m < n && voxels[m].key <= below + 2; ++m)
        pair(voxels[i].voxel, voxels[m].voxel);
    }
  }
}

}  // namespace uavtrack::detect
