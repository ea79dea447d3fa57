// Range image: an isolated dark speck inside a lit area is inpainted from its neighbours; dark
// areas larger than the speck size and the sky stay.
#include <catch2/catch.hpp>
#include <functional>

#include "detect_test_clouds.hpp"
#include "uavtrack/detect/range_image.hpp"

using namespace uavtrack;
using detect_test::point;

namespace {
// A lit wall filling a 40 x 20 pixel image (1 degree per pixel), bright except where dark.
std::vector<core::Point> wall(const std::function<bool(int, int)>& dark) {
  std::vector<core::Point> pts;
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < 40; ++u) {
      const double az = (20.0 - u - 0.5) * M_PI / 180.0, el = (10.0 - v - 0.5) * M_PI / 180.0;
      const double r = 10.0;
      pts.push_back(point(r * std::cos(el) * std::cos(az), r * std::cos(el) * std::sin(az),
                          r * std::sin(el), dark(u, v) ? 0 : 250));
    }
  return pts;
}
detect::RangeImageConfig config() {
  detect::RangeImageConfig c;
  c.width = 40;
  c.height = 20;
  c.fov_h_deg = 40.0;
  c.fov_v_deg = 20.0;
  c.equalize = false;
  c.distance_weight = 0.0;
  c.intensity_weight = 1.0;
  c.speck_threshold = 40;
  c.speck_max_area = 4;
  return c;
}
}  // namespace

TEST_CASE("a one-pixel dark speck takes its neighbours' value") {
  const auto img =
      detect::build_range_image(wall([](int u, int v) { return u == 10 && v == 10; }), config());
  CHECK(img.image().at(10, 10) == 250);
  CHECK(img.image().at(5, 5) == 250);
}

TEST_CASE("a dark area larger than the speck size is kept") {
  const auto img = detect::build_range_image(
      wall([](int u, int v) { return u >= 20 && u < 26 && v >= 5 && v < 11; }), config());
  CHECK(img.image().at(7, 22) == 0);
  auto c = config();
  c.speck_max_area = 0;  // off
  const auto kept =
      detect::build_range_image(wall([](int u, int v) { return u == 10 && v == 10; }), c);
  CHECK(kept.image().at(10, 10) == 0);
}
