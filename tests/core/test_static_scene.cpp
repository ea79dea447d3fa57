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

TEST_CASE("the scene answers the same however its points are split between learn calls") {
  // Making room moves the voxels a slice per learn call: scenes fed the same points in calls of
  // one scan and of a tenth of a scan (clearing the next table ahead) grow, forget and move at
  // other calls, and must agree.
  StaticSceneConfig c;
  c.memory_s = 1.0;  // voxels are forgotten, so making room drops some
  c.ready_s = 0.0;
  StaticSceneConfig ahead = c;
  ahead.clear_ahead = true;  // and one clears its next table ahead
  StaticScene whole(c), sliced(ahead);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3f> probes;
  std::size_t most = 0, fewer_after_most = 0;
  for (int k = 0; k < 1500; ++k) {
    const TimeNs t = k * kScan;
    const double s = 1e-9 * static_cast<double>(t);
    std::vector<Point> pts;
    // Ground passing by (new voxels all the time) and a wall that stays.
    for (int i = 0; i < 400; ++i)
      pts.push_back(at(10.0 + 4.0 * s + 8.0 * u(rng), -12.0 + 24.0 * u(rng), -1.5, t + i));
    for (int i = 0; i < 100; ++i) pts.push_back(at(30.0, -3.0 + 6.0 * u(rng), 2.0 * u(rng), t + i));
    if (k % 50 == 0) probes.emplace_back(pts.front().x, pts.front().y, pts.front().z);
    whole.learn(pts);
    for (std::size_t i = 0; i < pts.size(); i += 50)
      sliced.learn(
          std::span<const Point>(pts).subspan(i, std::min<std::size_t>(50, pts.size() - i)));
    if (k % 100 == 0) {  // a track starting on the ground
      whole.forget({12.0 + 4.0 * s, 0.0, -1.5}, 1.0);
      sliced.forget({12.0 + 4.0 * s, 0.0, -1.5}, 1.0);
    }
    REQUIRE(whole.voxels() == sliced.voxels());
    if (whole.voxels() < most) ++fewer_after_most;  // room was made: forgotten voxels dropped
    most = std::max(most, whole.voxels());
    if (k % 10 != 0) continue;
    for (const Eigen::Vector3f& p : probes) {
      REQUIRE(whole.bins_seen_at(p) == sliced.bins_seen_at(p));
      REQUIRE(whole.is_static(p) == sliced.is_static(p));
      REQUIRE(whole.seen_repeatedly(p) == sliced.seen_repeatedly(p));
    }
    double za = 0.0, zb = 0.0;
    REQUIRE(whole.ground_below(14.0 + 4.0 * s, 0.0, za) ==
            sliced.ground_below(14.0 + 4.0 * s, 0.0, zb));
    REQUIRE(za == zb);
  }
  // The ground kept passing into new voxels, and the old ones were forgotten and made room.
  CHECK(fewer_after_most > 0);
  CHECK(most > 16384 / 2);                         // beyond the first table's half: it grew too
  CHECK(whole.bins_seen_at(probes.front()) == 0);  // 15 s ago: forgotten
  CHECK(whole.is_static({30.0F, 0.0F, 1.0F}));     // the wall stays
  CHECK(whole.voxels_refused() == 0);
}

TEST_CASE("a voxel kept when room is made stays while the table is moved, forgotten or not") {
  // As if the whole table were moved at once: what decides is the bin room was made in, not the
  // bin in which a slice of the move reaches the voxel.
  StaticSceneConfig c;  // memory 10 s, bins of 0.1 s: a voxel seen once is forgotten 461 bins on
  StaticScene scene(c);
  std::vector<Point> early;  // 50 voxels, spread over the table's slots
  for (int i = 0; i < 50; ++i) early.push_back(at(5.1 + 0.25 * i, 0.1, 0.1, 0));
  scene.learn(early);
  // Bin 460: they are not forgotten yet, and 8,200 new voxels make room in the first table.
  std::vector<Point> grid;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 82; ++j)
      grid.push_back(at(20.0 + 0.25 * i + 0.1, -10.0 + 0.25 * j + 0.1, 0.1, 46'000'000'000));
  scene.learn(grid);
  // Later bins, one new voxel at a time: the move goes on slice by slice while they are
  // forgotten.
  for (int k = 1; k <= 20; ++k)
    scene.learn(
        std::vector<Point>{at(40.0 + 0.25 * k, 0.1, 5.1, 46'000'000'000 + k * 100'000'000)});
  CHECK(scene.voxels() == 50 + 8200 + 20);
  int kept = 0;
  for (const Point& p : early) kept += scene.bins_seen_at({p.x, p.y, p.z}) == 1 ? 1 : 0;
  CHECK(kept == 50);  // until room is made again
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
