#pragma once
// The points of a range image in pixel order, each pixel's in input order: a stable sort by
// pixel number as two counting passes over the low and the high digit of the pixel (least
// significant first), linear in the points plus the digits' bucket counts.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace uavtrack::detect {

// Buffers of stable_pixel_sort, kept between images.
struct StablePixelSortWorkspace {
  std::vector<std::uint32_t> by_low;  // indices, ordered by the low digit only
  std::vector<std::uint32_t> counts;
};

// order: the indices 0..n-1 of pixel_of (every pixel < pixels), sorted by pixel, stable;
// pixel_sorted[k] = pixel_of[order[k]].
inline void stable_pixel_sort(std::span<const std::uint32_t> pixel_of, std::uint32_t pixels,
                              std::vector<std::uint32_t>& order,
                              std::vector<std::uint32_t>& pixel_sorted,
                              StablePixelSortWorkspace& ws) {
  constexpr std::uint32_t kLowBits = 10, kLow = 1U << kLowBits;
  const auto n = static_cast<std::uint32_t>(pixel_of.size());
  const std::uint32_t highs = (std::max(pixels, 1U) - 1) / kLow + 1;
  // Scatters `from` (indices, or all of them when null) into `to` by a digit of their pixel.
  const auto pass = [&](const std::uint32_t* from, std::vector<std::uint32_t>& to,
                        std::uint32_t buckets, auto digit) {
    ws.counts.assign(buckets + 1, 0);
    for (std::uint32_t i = 0; i < n; ++i) ++ws.counts[digit(pixel_of[i]) + 1];
    for (std::uint32_t b = 1; b <= buckets; ++b) ws.counts[b] += ws.counts[b - 1];
    to.resize(n);
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t i = from ? from[k] : k;
      to[ws.counts[digit(pixel_of[i])]++] = i;
    }
  };
  pass(nullptr, ws.by_low, kLow, [](std::uint32_t p) { return p & (kLow - 1); });
  pass(ws.by_low.data(), order, highs, [](std::uint32_t p) { return p >> kLowBits; });
  pixel_sorted.resize(n);
  for (std::uint32_t k = 0; k < n; ++k) pixel_sorted[k] = pixel_of[order[k]];
}

}  // namespace uavtrack::detect
