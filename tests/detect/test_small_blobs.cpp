// Small blobs of a mask: the 8-connected blobs up to a size, with their boxes, the same blobs in
// the same order as OpenCV's connectedComponentsWithStats gives (which the speck removal used).
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <utility>

#include "uavtrack/detect/small_blobs.hpp"

using namespace uavtrack;
using detect::PixelRect;
using detect::Raster;

namespace {

// Random pixels set with probability `density`, in clumps (a set pixel sets its right neighbour
// with probability `clump`), so that blobs of every size from 1 pixel up occur.
Raster<std::uint8_t> random_mask(int w, int h, double density, double clump, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution set(density), grow(clump);
  Raster<std::uint8_t> m(h, w, 0);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (set(rng) || (u > 0 && m.at(v, u - 1) != 0 && grow(rng))) m.at(v, u) = 255;
  return m;
}

struct Expected {
  std::vector<PixelRect> boxes;
  Raster<std::uint8_t> mask;
};

// What OpenCV finds: its blobs of at most max_area pixels, in its label order.
Expected opencv_small_blobs(const Raster<std::uint8_t>& m, int max_area) {
  const cv::Mat in(m.height(), m.width(), CV_8UC1, const_cast<std::uint8_t*>(m.data()));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(in, labels, stats, centroids, 8, CV_32S);
  Expected e;
  std::vector<bool> small(static_cast<std::size_t>(n), false);
  for (int label = 1; label < n; ++label) {
    const int* s = stats.ptr<int>(label);
    if (s[cv::CC_STAT_AREA] > max_area) continue;
    small[static_cast<std::size_t>(label)] = true;
    e.boxes.push_back(
        {s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH], s[cv::CC_STAT_HEIGHT]});
  }
  e.mask.assign(m.height(), m.width(), 0);
  for (int v = 0; v < m.height(); ++v)
    for (int u = 0; u < m.width(); ++u)
      if (small[static_cast<std::size_t>(labels.at<int>(v, u))]) e.mask.at(v, u) = 255;
  return e;
}

}  // namespace

TEST_CASE("the small blobs, their boxes and their order are OpenCV's, on random masks") {
  detect::SmallBlobs found;
  unsigned seed = 11;
  int compared_boxes = 0;
  // Odd and even sizes (a last row or column of half blocks), sparse to dense; the range image's
  // own size, on which OpenCV labels in parallel stripes.
  for (const auto& [w, h] : {std::pair(37, 23), std::pair(64, 48), std::pair(1024, 275)})
    for (const double density : {0.02, 0.1, 0.3, 0.5})
      for (const int max_area : {1, 4, 12}) {
        const Raster<std::uint8_t> mask = random_mask(w, h, density, 0.5, seed++);
        const Expected want = opencv_small_blobs(mask, max_area);
        Raster<std::uint8_t> scratch = mask;
        detect::find_small_blobs(scratch, max_area, found);
        INFO(w << " x " << h << ", density " << density << ", max area " << max_area);
        REQUIRE(found.boxes.size() == want.boxes.size());
        CHECK(found.boxes == want.boxes);
        CHECK(found.mask == want.mask);
        CHECK(scratch == Raster<std::uint8_t>(h, w, 0));
        compared_boxes += static_cast<int>(want.boxes.size());
      }
  CHECK(compared_boxes > 1000);
}

TEST_CASE("blobs come in the order of their first 2 x 2 block, not of their first pixel") {
  // Pixel (u 5, v 0) comes first in a row-by-row scan; (u 0, v 1) lies in an earlier block.
  Raster<std::uint8_t> mask(4, 8, 0);
  mask.at(0, 5) = 255;
  mask.at(1, 0) = 255;
  mask.at(3, 3) = 255;  // and a blob of two pixels, diagonal neighbours: one 8-connected blob
  mask.at(2, 2) = 255;
  detect::SmallBlobs found;
  detect::find_small_blobs(mask, 4, found);
  REQUIRE(found.boxes.size() == 3);
  CHECK(found.boxes[0] == PixelRect{0, 1, 1, 1});
  CHECK(found.boxes[1] == PixelRect{5, 0, 1, 1});
  CHECK(found.boxes[2] == PixelRect{2, 2, 2, 2});
  CHECK(found.mask.at(3, 3) == 255);
  CHECK(found.mask.at(2, 3) == 0);
}

TEST_CASE("a blob larger than the limit is left out, and an empty mask has none") {
  Raster<std::uint8_t> mask(3, 6, 0);
  for (int u = 0; u < 5; ++u) mask.at(1, u) = 255;  // 5 pixels
  detect::SmallBlobs found;
  detect::find_small_blobs(mask, 4, found);
  CHECK(found.boxes.empty());
  CHECK(found.mask == Raster<std::uint8_t>(3, 6, 0));
  Raster<std::uint8_t> five(3, 6, 0);
  for (int u = 0; u < 5; ++u) five.at(1, u) = 255;
  detect::find_small_blobs(five, 5, found);
  CHECK(found.boxes == std::vector<PixelRect>{{0, 1, 5, 1}});
}
