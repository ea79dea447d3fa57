// Nearest-neighbour fill: every hole takes the value of a non-hole pixel at the least Euclidean
// distance, checked against a brute-force search over all pixels.
#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <utility>

#include "uavtrack/detect/nearest_fill.hpp"

using namespace uavtrack;

namespace {
struct Scene {
  detect::Raster<std::uint8_t> image, holes;
};

// Random values; a pixel is a hole with probability hole_fraction.
Scene random_scene(int w, int h, double hole_fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(0, 255);
  std::bernoulli_distribution is_hole(hole_fraction);
  Scene s{detect::Raster<std::uint8_t>(h, w), detect::Raster<std::uint8_t>(h, w)};
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      s.image.at(v, u) = static_cast<std::uint8_t>(value(rng));
      s.holes.at(v, u) = is_hole(rng) ? 255 : 0;
    }
  return s;
}

// Holes of `filled` inside target whose value is not that of any nearest source.
int wrong_fills(const Scene& before, const detect::Raster<std::uint8_t>& filled,
                const detect::PixelRect& target) {
  int wrong = 0;
  for (int v = 0; v < filled.height(); ++v)
    for (int u = 0; u < filled.width(); ++u) {
      const bool in_target = target.contains(u, v);
      if (!in_target || before.holes.at(v, u) == 0) {
        if (filled.at(v, u) != before.image.at(v, u)) ++wrong;
        continue;
      }
      long long best = std::numeric_limits<long long>::max();
      bool value_at_best = false;
      for (int sv = 0; sv < filled.height(); ++sv)
        for (int su = 0; su < filled.width(); ++su) {
          if (before.holes.at(sv, su) != 0) continue;
          const long long d2 =
              static_cast<long long>(su - u) * (su - u) + static_cast<long long>(sv - v) * (sv - v);
          const bool same = before.image.at(sv, su) == filled.at(v, u);
          if (d2 < best) {
            best = d2;
            value_at_best = same;
          } else if (d2 == best) {
            value_at_best = value_at_best || same;
          }
        }
      if (!value_at_best) ++wrong;
    }
  return wrong;
}
}  // namespace

TEST_CASE("every hole takes the value of a nearest non-hole pixel, sparse to dense holes") {
  detect::NearestFillWorkspace ws;
  unsigned seed = 1;
  // From holes with a neighbour next to them to rows of holes with their sources far away.
  for (const double fraction : {0.2, 0.5, 0.8, 0.95, 0.995})
    for (const auto& [width, height] : {std::pair(70, 30), std::pair(200, 12), std::pair(9, 120)}) {
      const Scene s = random_scene(width, height, fraction, seed++);
      detect::Raster<std::uint8_t> filled = s.image;
      detect::fill_nearest(filled, s.holes, ws);
      INFO("hole fraction " << fraction << ", " << width << " x " << height);
      CHECK(wrong_fills(s, filled, detect::PixelRect{0, 0, width, height}) == 0);
    }
}

TEST_CASE("a large hole is filled from its border, and a target fills only inside itself") {
  Scene s = random_scene(90, 40, 0.0, 7);
  for (int v = 5; v < 35; ++v)  // sources at least 30 pixels from the middle
    std::fill(s.holes.row(v) + 10, s.holes.row(v) + 70, std::uint8_t{255});
  detect::NearestFillWorkspace ws;
  detect::Raster<std::uint8_t> filled = s.image;
  detect::fill_nearest(filled, s.holes, ws);
  CHECK(wrong_fills(s, filled, detect::PixelRect{0, 0, 90, 40}) == 0);

  // A small target in the middle of the hole: its nearest sources lie far outside it.
  const detect::PixelRect target{38, 18, 3, 2};
  detect::Raster<std::uint8_t> part = s.image;
  detect::fill_nearest(part, s.holes, target, ws);
  CHECK(wrong_fills(s, part, target) == 0);
}

TEST_CASE("an image of holes only stays as it is") {
  Scene s = random_scene(20, 10, 1.0, 3);
  detect::Raster<std::uint8_t> filled = s.image;
  detect::NearestFillWorkspace ws;
  detect::fill_nearest(filled, s.holes, ws);
  CHECK(filled == s.image);
}

TEST_CASE("fill_nearest rejects an image and holes that differ in size") {
  detect::Raster<std::uint8_t> image(10, 10), holes(10, 11), tall(16384, 1), tall_holes(16384, 1);
  detect::NearestFillWorkspace ws;
  CHECK_THROWS_AS(detect::fill_nearest(image, holes, ws), std::invalid_argument);
  CHECK_THROWS_AS(detect::fill_nearest(tall, tall_holes, ws), std::invalid_argument);
}
