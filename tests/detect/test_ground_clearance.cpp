#include <catch2/catch.hpp>
#include <vector>

#include "uavtrack/detect/ground_clearance.hpp"

using namespace uavtrack;
using namespace uavtrack::detect;

namespace {
constexpr std::uint8_t kCube = 200;  // reflectivity of the detection's own points

// A floor at height z: points every 0.1 m over a square of half-width `half` around (x, y).
void add_floor(std::vector<core::Point>& pts, double x, double y, double z, double half) {
  for (double dx = -half; dx <= half + 1e-9; dx += 0.1)
    for (double dy = -half; dy <= half + 1e-9; dy += 0.1)
      pts.push_back({static_cast<float>(x + dx), static_cast<float>(y + dy), static_cast<float>(z),
                     50, 0, 0});
}

// The detection's own points: a cube of `size` around the centre.
void add_cube(std::vector<core::Point>& pts, const Eigen::Vector3d& c, double size) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        pts.push_back({static_cast<float>(c.x() - size / 2 + size * i / 3),
                       static_cast<float>(c.y() - size / 2 + size * j / 3),
                       static_cast<float>(c.z() - size / 2 + size * k / 3), kCube, 0, 0});
}

// The detection a detector would give for the cube: its centre, size and box (its pixels).
Detection cube_detection(const RangeImage& image, const Eigen::Vector3d& c, double size) {
  Detection d;
  d.position = c;
  d.extent = Eigen::Vector3d::Constant(size);
  int u0 = image.width(), v0 = image.height(), u1 = -1, v1 = -1;
  for (const auto& p : image.points()) {
    int u = 0, v = 0;
    if (p.reflectivity != kCube || !image.project(p.x, p.y, p.z, u, v)) continue;
    u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
  }
  REQUIRE(u1 >= u0);
  d.box.rect = detect::PixelRect{u0, v0, u1 - u0 + 1, v1 - v0 + 1};
  return d;
}
}  // namespace

TEST_CASE("a UAV over the floor is its bottom's height above the lowest point around it") {
  const Eigen::Vector3d c(8.0, 1.0, 1.0);
  std::vector<core::Point> pts;
  add_cube(pts, c, 0.3);
  add_floor(pts, c.x(), c.y(), -1.5, 1.0);
  const RangeImage image = build_range_image(pts, RangeImageConfig{});
  const Detection d = cube_detection(image, c, 0.3);
  const auto h = clearance_above_ground(image, d, 1.5);
  REQUIRE(h);
  CHECK(*h == Approx(1.0 - 0.15 + 1.5).margin(1e-6));
  CHECK(clear_of_ground(image, d, GroundClearanceConfig{}));
}

TEST_CASE("a box standing on the floor is not clear of it, unless the check is off") {
  const Eigen::Vector3d c(8.0, 1.0, 0.17);  // bottom 0.02 m above the floor at 0
  std::vector<core::Point> pts;
  add_cube(pts, c, 0.3);
  add_floor(pts, c.x(), c.y(), 0.0, 1.0);
  const RangeImage image = build_range_image(pts, RangeImageConfig{});
  const Detection d = cube_detection(image, c, 0.3);
  const auto h = clearance_above_ground(image, d, 1.5);
  REQUIRE(h);
  CHECK(*h == Approx(0.02).margin(1e-6));
  CHECK_FALSE(clear_of_ground(image, d, GroundClearanceConfig{0.3, 1.5}));
  CHECK(clear_of_ground(image, d, GroundClearanceConfig{0.0, 1.5}));
  CHECK(clear_of_ground(image, d, GroundClearanceConfig{0.01, 1.5}));
}

TEST_CASE("nothing in view below, or only far away, is no evidence either way") {
  const Eigen::Vector3d c(8.0, 1.0, 1.0);
  std::vector<core::Point> pts;
  add_cube(pts, c, 0.3);                         // its own points never count as ground
  add_floor(pts, c.x() + 3.0, c.y(), 0.5, 0.5);  // 2.5-3.5 m away: beyond search_m
  const RangeImage image = build_range_image(pts, RangeImageConfig{});
  const Detection d = cube_detection(image, c, 0.3);
  CHECK_FALSE(clearance_above_ground(image, d, 1.5));
  CHECK(clear_of_ground(image, d, GroundClearanceConfig{0.3, 1.5}));
  const auto wide = clearance_above_ground(image, d, 3.0);  // within a wider search
  REQUIRE(wide);
  CHECK(*wide == Approx(0.35).margin(1e-6));
}

TEST_CASE("no-return points at the origin are not taken for the ground") {
  const Eigen::Vector3d c(0.8, 0.0, 0.3);
  std::vector<core::Point> pts;
  add_cube(pts, c, 0.3);
  pts.push_back({0.0F, 0.0F, 0.0F, 0, 0, 0});
  const RangeImage image = build_range_image(pts, RangeImageConfig{});
  CHECK_FALSE(clearance_above_ground(image, cube_detection(image, c, 0.3), 1.5));
}

TEST_CASE("ground clearance settings out of range name the parameter") {
  CHECK(validate(GroundClearanceConfig{}).empty());
  const auto e = validate(GroundClearanceConfig{-1.0, 1.5});
  REQUIRE(e.size() == 1);
  CHECK(e[0].parameter == "min_clearance_m");
  const auto f = validate(GroundClearanceConfig{0.3, 200.0});
  REQUIRE(f.size() == 1);
  CHECK(f[0].parameter == "search_m");
}
