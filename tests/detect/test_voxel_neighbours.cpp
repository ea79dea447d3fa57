// The sweep over voxels sorted by key finds every pair of 26-neighbouring voxels once, and no
// other pair: checked against all pairs of random voxel sets, dense and sparse, with negative
// cells and columns that end at the ends of the sorted order.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "voxel_key.hpp"
#include "voxel_neighbours.hpp"

using uavtrack::detect::for_each_neighbour_pair;
using uavtrack::detect::KeyedVoxel;
using uavtrack::detect::voxel_key::pack;
using Cell = std::array<int, 3>;
using Pair = std::pair<std::uint32_t, std::uint32_t>;

namespace {
std::vector<Cell> random_cells(int n, int side, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> c(-side, side);
  std::set<Cell> unique;
  while (static_cast<int>(unique.size()) < n) unique.insert({c(rng), c(rng), c(rng)});
  std::vector<Cell> cells(unique.begin(), unique.end());
  std::shuffle(cells.begin(), cells.end(), rng);  // voxel numbers in no order of their keys
  return cells;
}

Pair ordered(std::uint32_t a, std::uint32_t b) { return a < b ? Pair{a, b} : Pair{b, a}; }

std::multiset<Pair> brute_force(const std::vector<Cell>& cells) {
  std::multiset<Pair> pairs;
  for (std::uint32_t a = 0; a < cells.size(); ++a)
    for (std::uint32_t b = a + 1; b < cells.size(); ++b) {
      bool near = true;
      for (std::size_t k = 0; k < 3; ++k) near = near && std::abs(cells[a][k] - cells[b][k]) <= 1;
      if (near) pairs.insert({a, b});
    }
  return pairs;
}

std::multiset<Pair> swept(const std::vector<Cell>& cells) {
  std::vector<KeyedVoxel> voxels;
  for (std::uint32_t v = 0; v < cells.size(); ++v)
    voxels.push_back({pack(cells[v][0], cells[v][1], cells[v][2]), v});
  std::multiset<Pair> pairs;
  for_each_neighbour_pair(voxels,
                          [&](std::uint32_t a, std::uint32_t b) { pairs.insert(ordered(a, b)); });
  CHECK(std::is_sorted(voxels.begin(), voxels.end(),
                       [](const KeyedVoxel& a, const KeyedVoxel& b) { return a.key < b.key; }));
  return pairs;
}
}  // namespace

TEST_CASE("the sweep finds each pair of neighbouring voxels once, in dense and sparse sets") {
  for (const auto& [n, side, seed] :
       {std::array<int, 3>{300, 4, 1}, {600, 6, 2}, {400, 30, 3}, {2000, 12, 4}, {50, 2, 5}}) {
    const std::vector<Cell> cells = random_cells(n, side, static_cast<unsigned>(seed));
    const std::multiset<Pair> expected = brute_force(cells);
    CAPTURE(n, side, expected.size());
    REQUIRE(expected.size() >= 10);  // even the sparse set has neighbours
    CHECK(swept(cells) == expected);
  }
}

TEST_CASE("a full 3 x 3 x 3 block has 158 pairs of neighbours") {
  std::vector<Cell> cells;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) cells.push_back({x, y, z});
  const std::multiset<Pair> pairs = swept(cells);
  // Per axis, 7 of the 9 ordered pairs of {-1, 0, 1} differ by at most one: 7^3 ordered pairs of
  // voxels, less the 27 of a voxel with itself, counted once.
  CHECK(pairs.size() == (7 * 7 * 7 - 27) / 2);
  CHECK(pairs == brute_force(cells));
}

TEST_CASE("voxels two cells apart, or only across a column's end, are no neighbours") {
  // (0, 0, 5) and (0, 1, -5) are next to each other in key order only; (0, 0, 0) and (2, 0, 0),
  // (0, 0, 0) and (0, 0, 2) are two cells apart.
  const std::vector<Cell> cells{{0, 0, 0}, {2, 0, 0}, {0, 0, 2}, {0, 0, 5}, {0, 1, -5}};
  CHECK(swept(cells).empty());
  std::vector<KeyedVoxel> none;
  int calls = 0;
  for_each_neighbour_pair(none, [&](std::uint32_t, std::uint32_t) { ++calls; });
  CHECK(calls == 0);
}
