// Range image: projection geometry, pixel classes, the points behind a pixel or a box.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <stdexcept>

#include "detect_test_clouds.hpp"
#include "uavtrack/detect/range_image.hpp"

using namespace uavtrack;
using detect::PixelClass;
using detect_test::point;

namespace {
detect::RangeImageConfig small_config() {
  detect::RangeImageConfig c;
  c.width = 80;
  c.height = 20;
  c.fov_h_deg = 80.0;  // 1 degree per pixel
  c.fov_v_deg = 20.0;
  c.equalize = false;
  c.speck_max_area = 0;
  return c;
}
}  // namespace

TEST_CASE("the optical axis falls in the centre pixel, left and up at the image's left and top") {
  const auto img = detect::build_range_image({}, small_config());
  int u = 0, v = 0;
  REQUIRE(img.project(10.0F, 0.0F, 0.0F, u, v));
  CHECK(u == 40);
  CHECK(v == 10);
  // 29.5 degrees to the left (y > 0): 10.5 pixels from the left edge.
  const float a = static_cast<float>(29.5 * M_PI / 180.0);
  REQUIRE(img.project(10.0F * std::cos(a), 10.0F * std::sin(a), 0.0F, u, v));
  CHECK(u == 10);
  // 5.5 degrees up: row 4.
  const float e = static_cast<float>(5.5 * M_PI / 180.0);
  REQUIRE(img.project(10.0F * std::cos(e), 0.0F, 10.0F * std::sin(e), u, v));
  CHECK(v == 4);
  // Behind the sensor or outside the field of view: no pixel.
  CHECK_FALSE(img.project(-10.0F, 0.0F, 0.0F, u, v));
  CHECK_FALSE(img.project(10.0F, 0.0F, 5.0F, u, v));
}

TEST_CASE("points beyond the range are left out and mark their direction as background") {
  const std::vector<core::Point> pts{point(10, 0, 0, 200), point(50, 0, 0.5, 100)};
  const auto img = detect::build_range_image(pts, small_config());
  REQUIRE(img.points().size() == 1);
  int u = 0, v = 0;
  REQUIRE(img.project(10.0F, 0.0F, 0.0F, u, v));
  CHECK(img.classes().at(v, u) == static_cast<std::uint8_t>(PixelClass::lit));
  CHECK(img.range().at(v, u) == Approx(10.0F));
  REQUIRE(img.points_in_pixel(u, v).size() == 1);
  int u2 = 0, v2 = 0;
  REQUIRE(img.project(50.0F, 0.0F, 0.5F, u2, v2));
  CHECK(img.classes().at(v2, u2) == static_cast<std::uint8_t>(PixelClass::no_return));
}

TEST_CASE("pixel value weighs normalised distance and intensity as configured") {
  auto c = small_config();
  c.distance_weight = 0.0;
  c.intensity_weight = 1.0;
  const std::vector<core::Point> pts{point(10, 0, 0, 255), point(20, 0.0, 1.0, 0)};
  const auto img = detect::build_range_image(pts, c);
  int u = 0, v = 0;
  REQUIRE(img.project(10.0F, 0.0F, 0.0F, u, v));
  CHECK(img.image().at(v, u) == 255);
  c.distance_weight = 1.0;
  c.intensity_weight = 0.0;
  const auto by_distance = detect::build_range_image(pts, c);
  // 10 m of 40 m: distance' = 1 - 0.25.
  CHECK(by_distance.image().at(v, u) == 191);
}

TEST_CASE("no-return points take the direction between their neighbours, unscanned stays apart") {
  // A sweep along the horizon: returns at the ends, (0,0,0) in between (sky), then a jump.
  std::vector<core::Point> pts;
  const auto at = [](double az_deg, double r) {
    const double a = az_deg * M_PI / 180.0;
    return point(r * std::cos(a), r * std::sin(a), 0.0, 100);
  };
  pts.push_back(at(2.0, 10.0));
  for (int i = 0; i < 4; ++i) pts.push_back(point(0, 0, 0));
  pts.push_back(at(-0.5, 10.0));
  auto c = small_config();
  c.max_interpolation_deg = 3.0;
  const auto img = detect::build_range_image(pts, c);
  int u = 0, v = 0;
  const core::Point mid = at(1.0, 10.0);  // between the two returns
  REQUIRE(img.project(mid.x, mid.y, mid.z, u, v));
  CHECK(img.classes().at(v, u) == static_cast<std::uint8_t>(PixelClass::no_return));
  CHECK(img.image().at(v, u) == c.no_return_value);
  // Far from any ray: unscanned, filled from the nearest scanned pixel.
  CHECK(img.classes().at(0, 0) == static_cast<std::uint8_t>(PixelClass::unscanned));

  // Neighbours too far apart (a jump across the pattern): the zeros get no direction.
  std::vector<core::Point> jump{at(30.0, 10.0), point(0, 0, 0), at(-30.0, 10.0)};
  const auto img2 = detect::build_range_image(jump, c);
  CHECK(img2.classes().at(v, u) == static_cast<std::uint8_t>(PixelClass::unscanned));
}

TEST_CASE("interleaved laser lines: the stride pairs each zero with its own line") {
  std::vector<core::Point> pts;
  const auto at = [](double az_deg, double el_deg) {
    const double a = az_deg * M_PI / 180.0, e = el_deg * M_PI / 180.0;
    return point(10 * std::cos(e) * std::cos(a), 10 * std::cos(e) * std::sin(a), 10 * std::sin(e));
  };
  // Two lines alternate: line 0 at +5.5 deg, line 1 at -5 deg; line 0 has a zero in the middle.
  pts.push_back(at(2.5, 5.5));
  pts.push_back(at(2, -5));
  pts.push_back(point(0, 0, 0));
  pts.push_back(at(1, -5));
  pts.push_back(at(0.5, 5.5));
  auto c = small_config();
  c.zero_neighbour_stride = 2;
  const auto img = detect::build_range_image(pts, c);
  int u = 0, v = 0;
  REQUIRE(img.project(at(1.5, 5.5).x, at(1.5, 5.5).y, at(1.5, 5.5).z, u, v));
  CHECK(img.classes().at(v, u) == static_cast<std::uint8_t>(PixelClass::no_return));
}

TEST_CASE("points_in_box returns the indices of the points in the box, clipped to the image") {
  std::vector<core::Point> pts;
  for (int i = 0; i < 10; ++i) pts.push_back(point(10, 0.01 * i, 0));
  pts.push_back(point(10, 5, 0));
  const auto img = detect::build_range_image(pts, small_config());
  int u = 0, v = 0;
  REQUIRE(img.project(10.0F, 0.0F, 0.0F, u, v));
  const auto inside = img.points_in_box(detect::PixelRect{u - 1, v - 1, 3, 3});
  CHECK(inside.size() == 10);
  CHECK(img.points_in_box(detect::PixelRect{-100, -100, 1000, 1000}).size() == 11);
  CHECK(img.points_in_box(detect::PixelRect{500, 500, 3, 3}).empty());
}

TEST_CASE("a pixel's points and a box's come in input order, pixel by pixel along the rows") {
  // Two pixels of one row and one of the row below, their points interleaved in the input.
  const std::vector<core::Point> pts{point(10, 0, 0), point(10, -0.35, 0), point(10, -0.01, 0),
                                     point(10, 0, -0.2), point(10, -0.36, 0)};
  const auto img = detect::build_range_image(pts, small_config());
  int u = 0, v = 0, u2 = 0, v2 = 0;
  REQUIRE(img.project(10.0F, 0.0F, 0.0F, u, v));
  REQUIRE(img.project(10.0F, -0.35F, 0.0F, u2, v2));
  REQUIRE(v2 == v);
  REQUIRE(u2 == u + 2);
  const auto first = img.points_in_pixel(u, v);
  CHECK(std::vector<std::uint32_t>(first.begin(), first.end()) == std::vector<std::uint32_t>{0, 2});
  const auto second = img.points_in_pixel(u2, v2);
  CHECK(std::vector<std::uint32_t>(second.begin(), second.end()) ==
        std::vector<std::uint32_t>{1, 4});
  CHECK(img.points_in_pixel(u + 1, v).empty());
  CHECK(img.points_in_box(detect::PixelRect{u, v, 3, 2}) ==
        std::vector<std::uint32_t>{0, 2, 1, 4, 3});
}

TEST_CASE("an image built without its pixels has the same points per pixel and box") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> lateral(-8.0F, 8.0F), height(-1.5F, 1.5F);
  std::vector<core::Point> pts;
  for (int i = 0; i < 5000; ++i)
    pts.push_back(i % 17 == 0 ? point(0, 0, 0) : point(10, lateral(rng), height(rng), i % 256));
  pts.push_back(point(60, 0, 0));  // beyond the range
  const auto c = small_config();
  detect::RangeImageWorkspace ws;
  const auto full = detect::build_range_image(pts, c, 0, ws, detect::RangeImageContent::pixels);
  const auto bare = detect::build_range_image(pts, c, 0, ws, detect::RangeImageContent::points);
  CHECK(full.has_pixels());
  CHECK_FALSE(bare.has_pixels());
  CHECK_THROWS_AS(bare.image(), std::logic_error);
  CHECK_THROWS_AS(bare.classes(), std::logic_error);
  CHECK_THROWS_AS(bare.range(), std::logic_error);
  REQUIRE(bare.points().size() == full.points().size());
  CHECK(bare.points().size() == 5000 - 5000 / 17 - 1);
  std::size_t listed = 0;
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const auto a = full.points_in_pixel(u, v), b = bare.points_in_pixel(u, v);
      REQUIRE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
      listed += a.size();
    }
  CHECK(listed == full.points().size());
  for (const detect::PixelRect box :
       {detect::PixelRect{3, 2, 10, 7}, detect::PixelRect{-5, -5, 200, 200},
        detect::PixelRect{79, 19, 1, 1}})
    CHECK(full.points_in_box(box) == bare.points_in_box(box));
  // The same workspace builds the pixels again after a build without them.
  const auto again = detect::build_range_image(pts, c, 0, ws, detect::RangeImageContent::pixels);
  CHECK(again.image() == full.image());
  CHECK(again.classes() == full.classes());
}

TEST_CASE("an image built into a recycled image's buffers is the one built afresh") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> lateral(-3.0, 3.0), height(-1.5, 1.5);
  const auto cloud = [&](int n) {
    std::vector<core::Point> pts;
    for (int i = 0; i < n; ++i)
      pts.push_back(i % 13 == 0 ? point(0, 0, 0) : point(8, lateral(rng), height(rng), i % 256));
    return pts;
  };
  const auto big = cloud(6000), small = cloud(900);
  const auto c = small_config();
  detect::RangeImageWorkspace fresh_ws;
  const auto fresh = detect::build_range_image(small, c, 5, fresh_ws);
  // A larger image with its pixels, then one without, each handed back before the next build.
  detect::RangeImageWorkspace ws;
  detect::recycle(detect::build_range_image(big, c, 1, ws), ws);
  const auto points_only =
      detect::build_range_image(small, c, 5, ws, detect::RangeImageContent::points);
  CHECK_FALSE(points_only.has_pixels());
  REQUIRE(points_only.points().size() == fresh.points().size());
  detect::recycle(detect::build_range_image(big, c, 2, ws), ws);
  const auto reused = detect::build_range_image(small, c, 5, ws);
  REQUIRE(reused.points().size() == fresh.points().size());
  for (std::size_t k = 0; k < fresh.points().size(); ++k) {
    REQUIRE(reused.points()[k].y == fresh.points()[k].y);
    REQUIRE(points_only.points()[k].z == fresh.points()[k].z);
  }
  const detect::PixelRect whole{0, 0, c.width, c.height};
  CHECK(reused.points_in_box(whole) == fresh.points_in_box(whole));
  CHECK(points_only.points_in_box(whole) == fresh.points_in_box(whole));
  CHECK(reused.image() == fresh.image());
  CHECK(reused.classes() == fresh.classes());
  CHECK(reused.range() == fresh.range());
  CHECK(reused.t_ns == 5);
}

TEST_CASE("range image configuration errors name the parameter") {
  auto c = small_config();
  c.width = 2;
  c.max_range_m = -1.0;
  const auto e = detect::validate(c);
  REQUIRE(e.size() == 2);
  CHECK(e[0].parameter == "width");
  CHECK(e[1].parameter == "max_range_m");
}
