// Nearest-neighbour fill: every hole takes the value of a non-hole pixel at the least Euclidean
// distance, checked against a brute-force search over all pixels.
#include <catch2/catch.hpp>
#include <limits>
#include <opencv2/core.hpp>
#include <random>

#include "uavtrack/detect/nearest_fill.hpp"

using namespace uavtrack;

namespace {
struct Scene {
  cv::Mat image, holes;
};

// Random values; a pixel is a hole with probability hole_fraction.
Scene random_scene(int w, int h, double hole_fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(0, 255);
  std::bernoulli_distribution is_hole(hole_fraction);
  Scene s{cv::Mat(h, w, CV_8UC1), cv::Mat(h, w, CV_8UC1)};
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      s.image.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(value(rng));
      s.holes.at<std::uint8_t>(v, u) = is_hole(rng) ? 255 : 0;
    }
  return s;
}

// Holes of `filled` inside target whose value is not that of any nearest source.
int wrong_fills(const Scene& before, const cv::Mat& filled, const cv::Rect& target) {
  int wrong = 0;
  for (int v = 0; v < filled.rows; ++v)
    for (int u = 0; u < filled.cols; ++u) {
      const bool in_target = target.contains(cv::Point(u, v));
      if (!in_target || before.holes.at<std::uint8_t>(v, u) == 0) {
        if (filled.at<std::uint8_t>(v, u) != before.image.at<std::uint8_t>(v, u)) ++wrong;
        continue;
      }
      long long best = std::numeric_limits<long long>::max();
      bool value_at_best = false;
      for (int sv = 0; sv < filled.rows; ++sv)
        for (int su = 0; su < filled.cols; ++su) {
          if (before.holes.at<std::uint8_t>(sv, su) != 0) continue;
          const long long d2 =
              static_cast<long long>(su - u) * (su - u) + static_cast<long long>(sv - v) * (sv - v);
          const bool same = before.image.at<std::uint8_t>(sv, su) == filled.at<std::uint8_t>(v, u);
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
    for (const cv::Size size : {cv::Size(70, 30), cv::Size(200, 12), cv::Size(9, 120)}) {
      const Scene s = random_scene(size.width, size.height, fraction, seed++);
      cv::Mat filled = s.image.clone();
      detect::fill_nearest(filled, s.holes, ws);
      INFO("hole fraction " << fraction << ", " << size.width << " x " << size.height);
      CHECK(wrong_fills(s, filled, cv::Rect(0, 0, size.width, size.height)) == 0);
    }
}

TEST_CASE("a large hole is filled from its border, and a target fills only inside itself") {
  Scene s = random_scene(90, 40, 0.0, 7);
  s.holes(cv::Rect(10, 5, 60, 30)).setTo(255);  // sources at least 30 pixels from the middle
  detect::NearestFillWorkspace ws;
  cv::Mat filled = s.image.clone();
  detect::fill_nearest(filled, s.holes, ws);
  CHECK(wrong_fills(s, filled, cv::Rect(0, 0, 90, 40)) == 0);

  // A small target in the middle of the hole: its nearest sources lie far outside it.
  const cv::Rect target(38, 18, 3, 2);
  cv::Mat part = s.image.clone();
  detect::fill_nearest(part, s.holes, target, ws);
  CHECK(wrong_fills(s, part, target) == 0);
}

TEST_CASE("an image of holes only stays as it is") {
  Scene s = random_scene(20, 10, 1.0, 3);
  cv::Mat filled = s.image.clone();
  detect::NearestFillWorkspace ws;
  detect::fill_nearest(filled, s.holes, ws);
  CHECK(cv::countNonZero(filled != s.image) == 0);
}

TEST_CASE("fill_nearest rejects images that are not 8-bit single channel or differ in size") {
  cv::Mat image(10, 10, CV_8UC1, cv::Scalar(0)), holes(10, 11, CV_8UC1, cv::Scalar(0));
  detect::NearestFillWorkspace ws;
  CHECK_THROWS_AS(detect::fill_nearest(image, holes, ws), std::invalid_argument);
  cv::Mat wide(10, 10, CV_16UC1, cv::Scalar(0));
  CHECK_THROWS_AS(detect::fill_nearest(wide, holes(cv::Rect(0, 0, 10, 10)), ws),
                  std::invalid_argument);
}
