#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "uavtrack/core/static_scene.hpp"

using namespace uavtrack::core;

namespace {

constexpr TimeNs kScan = 10'000'000;  // 10 ms

Point at(double x, double y, double z, TimeNs t) {
  return Point{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 50, 0x10, t};
}

// One scan at time t: 50 points on a wall at x = 10 (y, z in [-1, 1]), a floor patch at
// z = -1.5, and the points `extra` adds.
template <typename Extra>
std::vector<Point> scan(TimeNs t, std::mt19937& rng, Extra&& extra) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Point> p;
  for (int i = 0; i < 50; ++i) p.push_back(at(10.0, u(rng), u(rng), t));
  for (int i = 0; i < 50; ++i) p.push_back(at(5.0 + u(rng), u(rng), -1.5, t));
  extra(p, t);
  return p;
}

const auto kNothing = [](std::vector<Point>&, TimeNs) {};

}  // namespace

TEST_CASE("a wall and the floor become static, a walker and a flying UAV never do") {
  StaticScene scene;
  std::mt19937 rng(1);
  // A UAV flying along y at 3 m/s at 6 m, and a person walking at 1 m/s at 8 m.
  const auto movers = [](std::vector<Point>& p, TimeNs t) {
    const double s = 1e-9 * static_cast<double>(t);
    for (int i = 0; i < 5; ++i) p.push_back(at(6.0, -4.0 + 3.0 * s, 0.5 + 0.01 * i, t));
    for (int i = 0; i < 20; ++i) p.push_back(at(8.0, -3.0 + 1.0 * s, -1.4 + 0.09 * i, t));
  };
  CHECK_FALSE(scene.ready());
  CHECK_FALSE(scene.is_static({10.0F, 0.0F, 0.0F}));                        // nothing learnt
  for (int k = 0; k < 500; ++k) scene.learn(scan(k * kScan, rng, movers));  // 5 s
  REQUIRE(scene.ready());
  CHECK(scene.learnt_s() == Approx(5.0));
  CHECK(scene.is_static({10.0F, 0.1F, 0.1F}));
  CHECK(scene.is_static({5.2F, -0.3F, -1.5F}));
  CHECK(scene.near_static({9.8F, 0.1F, 0.1F}));  // next to the wall
  for (double s = 0.5; s < 5.0; s += 0.5) {
    INFO("at " << s << " s");
    CHECK_FALSE(
        scene.is_static({6.0F, static_cast<float>(-4.0 + 3.0 * s), 0.52F}));  // where the UAV flew
    CHECK_FALSE(scene.is_static({8.0F, static_cast<float>(-3.0 + s), -0.5F}));  // the walker
  }
  double ground = 0.0;
  REQUIRE(scene.ground_below(5.0, 0.0, ground));
  CHECK(ground == Approx(-1.5).margin(0.01));
  CHECK_FALSE(scene.ground_below(40.0, 30.0, ground));  // nothing known there
}

TEST_CASE("a tracked UAV that hovers is not learnt, one that hovers untracked becomes static") {
  std::mt19937 rng(2);
  const Eigen::Vector3d hover(7.0, 1.0, 0.5);
  const auto uav = [&](std::vector<Point>& p, TimeNs t) {
    for (int i = 0; i < 6; ++i) p.push_back(at(hover.x(), hover.y() + 0.03 * i, hover.z(), t));
  };
  StaticScene tracked, untracked;
  const ExclusionZone zone{hover, 0.4};
  for (int k = 0; k < 600; ++k) {
    const auto points = scan(k * kScan, rng, uav);
    tracked.learn(points, &zone);
    untracked.learn(points);
  }
  const Eigen::Vector3f p = hover.cast<float>();
  CHECK_FALSE(tracked.is_static(p));
  CHECK(tracked.bins_seen_at(p) == 0);
  CHECK(untracked.is_static(p));
  // A track started there: the place is forgotten, the rest of the scene is kept.
  untracked.forget(hover, 0.4);
  CHECK_FALSE(untracked.is_static(p));
  CHECK(untracked.bins_seen_at(p) == 0);
  CHECK(untracked.is_static({10.0F, 0.0F, 0.0F}));
}

TEST_CASE("a box set down becomes static after a while and is forgotten after it is gone") {
  StaticSceneConfig c;
  c.memory_s = 10.0;
  StaticScene scene(c);
  std::mt19937 rng(3);
  const Eigen::Vector3f box(12.0F, -2.0F, -1.0F);
  bool present = false;
  const auto with_box = [&](std::vector<Point>& p, TimeNs t) {
    if (present)
      for (int i = 0; i < 4; ++i) p.push_back(at(box.x(), box.y(), box.z() + 0.02 * i, t));
  };
  int k = 0;
  for (; k < 1000; ++k) scene.learn(scan(k * kScan, rng, with_box));  // 10 s without the box
  present = true;
  for (int j = 0; j < 100; ++j, ++k) scene.learn(scan(k * kScan, rng, with_box));
  CHECK_FALSE(scene.is_static(box));  // 1 s: not yet (static_fraction of the memory is 3 s)
  for (int j = 0; j < 500; ++j, ++k) scene.learn(scan(k * kScan, rng, with_box));
  CHECK(scene.is_static(box));  // 6 s
  present = false;
  for (int j = 0; j < 2000; ++j, ++k) scene.learn(scan(k * kScan, rng, with_box));
  CHECK_FALSE(scene.is_static(box));  // gone for 20 s
  CHECK(scene.is_static({10.0F, 0.0F, 0.0F}));
}

TEST_CASE("seen again and again: a sparse surface over seconds, not a far UAV flying through") {
  StaticScene scene;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // A box top seen edge-on: one return every 0.3 s somewhere on 2 x 1 m; a far UAV: one return
  // every 0.1 s while it flies 4 m/s towards the sensor.
  const auto sparse = [&](std::vector<Point>& p, TimeNs t) {
    if (t % (30 * kScan) == 0) p.push_back(at(20.0 + 2.0 * u(rng), 4.0 + u(rng), -0.5, t));
    const double s = 1e-9 * static_cast<double>(t);
    if (t % (10 * kScan) == 0) p.push_back(at(30.0 - 4.0 * s, -3.0, 0.5, t));
  };
  for (int k = 0; k < 600; ++k) scene.learn(scan(k * kScan, rng, sparse));
  CHECK(scene.seen_repeatedly({21.0F, 4.5F, -0.5F}));
  CHECK_FALSE(scene.is_static({21.0F, 4.5F, -0.5F}));  // too sparse to be static
  for (double s = 0.5; s < 6.0; s += 0.5) {
    INFO("UAV at " << s << " s");
    CHECK_FALSE(scene.seen_repeatedly({static_cast<float>(30.0 - 4.0 * s), -3.0F, 0.5F}));
  }
}

TEST_CASE("a restarted clock continues the bins and bad points are skipped") {
  StaticScene scene;
  std::mt19937 rng(5);
  for (int k = 0; k < 300; ++k) scene.learn(scan(5'000'000'000 + k * kScan, rng, kNothing));
  REQUIRE(scene.is_static({10.0F, 0.0F, 0.0F}));
  const double before = scene.learnt_s();
  // The device rebooted: its clock starts again near 0.
  for (int k = 0; k < 100; ++k) scene.learn(scan(10'000'000 + k * kScan, rng, kNothing));
  CHECK(scene.learnt_s() == Approx(before + 1.0).margin(0.11));
  CHECK(scene.is_static({10.0F, 0.0F, 0.0F}));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Point> bad = {
      at(0, 0, 0, 0), {nan, 1.0F, 1.0F, 0, 0, 0}, at(1e9, 0, 0, 0), at(0, -1e9, 0, 0)};
  const std::size_t voxels = scene.voxels();
  scene.learn(bad);
  CHECK(scene.voxels() == voxels);
}

TEST_CASE("voxels long forgotten make room: the table does not grow with a moving crowd") {
  StaticSceneConfig c;
  c.memory_s = 1.0;
  StaticScene scene(c);
  std::mt19937 rng(6);
  std::size_t largest = 0;
  for (int k = 0; k < 20000; ++k) {  // 200 s of a walker crossing new ground all the time
    const double s = 1e-9 * static_cast<double>(k * kScan);
    const auto walker = [s](std::vector<Point>& p, TimeNs t) {
      for (int i = 0; i < 10; ++i) p.push_back(at(15.0 + 0.5 * s, -20.0 + 0.2 * s, 0.1 * i, t));
    };
    scene.learn(scan(k * kScan, rng, walker));
    largest = std::max(largest, scene.voxels());
  }
  CHECK(largest < 20000);  // the walker alone passes about 100 m of new voxels
  CHECK(scene.voxels_refused() == 0);
}

TEST_CASE(
    "a voxel revisited within its bin keeps its lowest point, and counts again after forget") {
  StaticSceneConfig c;
  c.ready_s = 0.0;
  StaticScene scene(c);
  // Voxel (20, 0, 0) of 0.25 m: its floor at x 5.0-5.25, heights 0.20 then, with another voxel
  // in between, 0.22 (no lower) and 0.05 (lower), all in the first bin; three bins in all.
  for (int bin = 0; bin < 3; ++bin) {
    const TimeNs t = bin * 100'000'000;
    scene.learn(std::vector<Point>{at(5.1, 0.1, 0.20, t), at(7.1, 0.1, 0.1, t),
                                   at(5.1, 0.1, 0.22, t + 1), at(8.1, 0.1, 0.1, t + 1),
                                   at(5.1, 0.1, bin == 0 ? 0.05 : 0.2, t + 2)});
  }
  CHECK(scene.bins_seen_at({5.1F, 0.1F, 0.1F}) == 3);
  double ground = 0.0;
  REQUIRE(scene.ground_below(5.1, 0.1, ground));
  CHECK(ground == Approx(0.05).margin(0.002));  // the voxel's lowest point, to 1/255 of it

  // Forgotten, then seen again in the bin it was last counted in: it counts from nothing.
  scene.forget({5.1, 0.1, 0.1}, 0.1);
  CHECK(scene.bins_seen_at({5.1F, 0.1F, 0.1F}) == 0);
  scene.learn(std::vector<Point>{at(5.1, 0.1, 0.2, 200'000'003)});
  CHECK(scene.bins_seen_at({5.1F, 0.1F, 0.1F}) == 1);
}

TEST_CASE("scene configuration out of range names its key") {
  StaticSceneConfig c;
  c.voxel_m = 0.0;
  c.static_fraction = 2.0;
  const ConfigErrors e = validate(c);
  REQUIRE(e.size() == 2);
  CHECK(e[0].parameter == "scene.voxel_m");
  CHECK(e[1].parameter == "scene.static_fraction");
}
