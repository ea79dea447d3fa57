// The picture of a detection: the range image in grey, the detection's box in green and the
// candidates' in yellow, each a margin outside the box.
#include <catch2/catch.hpp>

#include "detect_test_clouds.hpp"
#include "uavtrack/detect/detection_picture.hpp"

using namespace uavtrack;
using detect::Bgr;

namespace {
detect::Detection at_box(int x, int y, int w, int h) {
  detect::Detection d;
  d.box.rect = {x, y, w, h};
  d.range_m = 12.5;
  d.cluster_points = 40;
  return d;
}
}  // namespace

TEST_CASE("the picture is the range image in grey with the boxes drawn a margin around them") {
  std::vector<core::Point> pts;
  for (int i = 0; i < 200; ++i)
    pts.push_back(detect_test::point(10.0, -2.0 + 0.02 * i, 0.1 * (i % 7), 120));
  const detect::RangeImage image = detect::build_range_image(pts, detect::RangeImageConfig{});
  const detect::Detection found = at_box(400, 100, 20, 10);
  const detect::Detection waiting = at_box(700, 200, 8, 8);
  const detect::Picture p = detect::draw_detections(image, found, {waiting});

  REQUIRE(p.width() == image.width());
  REQUIRE(p.height() == image.height());
  const auto grey = [&](int v, int u) {
    const std::uint8_t g = image.image().at(v, u);
    return Bgr{g, g, g};
  };
  CHECK(p.at(5, 5) == grey(5, 5));          // away from every box and label
  CHECK(p.at(105, 410) == grey(105, 410));  // inside the box: the image as it is
  // The outline, 3 pixels outside the box: its left edge, and the candidate's bottom edge.
  CHECK(p.at(105, 397) == (Bgr{0, 255, 0}));
  CHECK(p.at(210, 704) == (Bgr{0, 220, 255}));
  // A label above the detection's box, in its colour.
  int labelled = 0;
  for (int v = 85; v < 97; ++v)
    for (int u = 397; u < 480; ++u) labelled += p.at(v, u) == Bgr{0, 255, 0} ? 1 : 0;
  CHECK(labelled > 20);
}

TEST_CASE("without a detection or candidates the picture is the grey image") {
  const detect::RangeImage image =
      detect::build_range_image(std::vector<core::Point>{detect_test::point(10.0, 0.0, 0.0, 200)},
                                detect::RangeImageConfig{});
  const detect::Picture p = detect::draw_detections(image, std::nullopt, {});
  for (int v = 0; v < p.height(); v += 25)
    for (int u = 0; u < p.width(); u += 50) {
      const std::uint8_t g = image.image().at(v, u);
      REQUIRE(p.at(v, u) == (Bgr{g, g, g}));
    }
}
