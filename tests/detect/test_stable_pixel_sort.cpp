// The range image's sort of its points by pixel: the same order as a stable comparison sort, for
// crowded and sparse pixels, a grid larger than one digit, one pixel, and no points.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <numeric>
#include <random>
#include <vector>

#include "uavtrack/detect/stable_pixel_sort.hpp"

using uavtrack::detect::stable_pixel_sort;
using uavtrack::detect::StablePixelSortWorkspace;

namespace {
std::vector<std::uint32_t> stable_reference(const std::vector<std::uint32_t>& pixel_of) {
  std::vector<std::uint32_t> order(pixel_of.size());
  std::iota(order.begin(), order.end(), 0U);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return pixel_of[a] < pixel_of[b]; });
  return order;
}
}  // namespace

TEST_CASE("points sorted by pixel keep their input order within a pixel") {
  StablePixelSortWorkspace ws;  // reused across the cases, as between images
  for (const auto& [n, pixels, seed] : {std::array<std::uint32_t, 3>{20000, 281600, 1},
                                        {20000, 300, 2},
                                        {5000, 1024, 3},
                                        {5000, 1025, 4},
                                        {100, 8192U * 8192U, 5},
                                        {64, 1, 6},
                                        {0, 281600, 7}}) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::uint32_t> pixel(0, pixels - 1);
    std::vector<std::uint32_t> pixel_of(n);
    for (auto& p : pixel_of) p = pixel(rng);
    std::vector<std::uint32_t> order, sorted;
    stable_pixel_sort(pixel_of, pixels, order, sorted, ws);
    CAPTURE(n, pixels);
    REQUIRE(order == stable_reference(pixel_of));
    REQUIRE(sorted.size() == n);
    for (std::size_t k = 0; k < n; ++k) REQUIRE(sorted[k] == pixel_of[order[k]]);
  }
}
