// The built-in detector: a UAV-sized cluster in free space is taken, also 0.5 m above the floor;
// a person standing on the floor, a far person sampled into separate fragments, a box on the
// floor and a blob next to a wall are not; a fast UAV's fragmented streak is joined by the second
// pass; a far UAV's few returns over a second are found by the third, but not with company moving
// along or on a surface seen while the model learnt; confirmation over two images.
#include <catch2/catch.hpp>
#include <functional>

#include "detect_test_clouds.hpp"
#include "uavtrack/detect/builtin_detector.hpp"

using namespace uavtrack;
using detect_test::add_box;

namespace {
constexpr core::TimeNs kScan = 100'000'000;  // images 0.1 s apart

using Objects =
    std::function<void(std::vector<core::Point>&, std::mt19937&, core::TimeNs, core::TimeNs)>;

// One image: the floor (a grid floor_step_m apart), a wall and the given objects, point times
// within the image's 0.3 s.
detect::RangeImage scene(int k, const Objects& objects, double floor_step_m = 0.15) {
  std::mt19937 rng(static_cast<unsigned>(100 + k));
  std::vector<core::Point> pts;
  detect_test::add_floor(pts, floor_step_m);
  const core::TimeNs t1 = (k + 3) * kScan, t0 = t1 - 3 * kScan;
  add_box(pts, rng, {25.0, -10.0, -1.5}, {25.1, 10.0, 3.0}, 6000, 100, t0, t1);  // back wall
  objects(pts, rng, t0, t1);
  return detect::build_range_image(pts, detect::RangeImageConfig{}, t1);
}

std::optional<detect::Detection> run(detect::BuiltinDetector& d, int images, const Objects& objects,
                                     double floor_step_m = 0.15) {
  std::optional<detect::Detection> found;
  for (int k = 0; k < images && !found; ++k) found = d.detect(scene(k, objects, floor_step_m));
  return found;
}
}  // namespace

TEST_CASE("a UAV-sized cluster in free space above the floor is detected after confirmation") {
  detect::BuiltinDetector d;
  const auto uav = [](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0,
                      core::TimeNs t1) {
    add_box(p, rng, {12.0, 2.0, 0.0}, {12.3, 2.4, 0.2}, 40, 20, t0, t1);
  };
  CHECK_FALSE(d.detect(scene(0, uav)));  // one image: a candidate, not yet confirmed
  REQUIRE(d.candidates().size() == 1);
  const auto found = d.detect(scene(1, uav));
  REQUIRE(found);
  CHECK((found->position - Eigen::Vector3d(12.15, 2.2, 0.1)).norm() < 0.1);
  CHECK(found->box.rect.area() > 0);
}

TEST_CASE("a person standing on the floor is not a UAV") {
  detect::BuiltinDetector d;
  const auto person = [](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0,
                         core::TimeNs t1) {
    add_box(p, rng, {10.0, -1.0, -1.5}, {10.3, -0.5, 0.25}, 400, 45, t0, t1);
  };
  CHECK_FALSE(run(d, 10, person));
}

TEST_CASE("a person's upper body, its legs unseen, is too tall for a UAV") {
  detect::BuiltinDetector d;
  const auto torso = [](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0,
                        core::TimeNs t1) {
    add_box(p, rng, {10.0, -1.0, -0.6}, {10.3, -0.5, 0.25}, 200, 45, t0, t1);
  };
  CHECK_FALSE(run(d, 10, torso));
  CHECK(d.counters().rejected_size > 0);
}

TEST_CASE("a UAV-sized box on the floor is not a UAV") {
  detect::BuiltinDetector d;
  const auto box = [](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0,
                      core::TimeNs t1) {
    // Its bottom unseen and the floor sampled 1 m apart, as far away (so it does not join the
    // floor): 0.2 m above the ground, it is still too close to it.
    add_box(p, rng, {8.45, 1.45, -1.3}, {8.65, 1.65, -1.05}, 60, 60, t0, t1);
  };
  CHECK_FALSE(run(d, 10, box, 1.0));
  CHECK(d.counters().rejected_clearance > 0);
}

TEST_CASE("a UAV flying 0.5 m above the floor is detected: the floor is no neighbour") {
  detect::BuiltinDetector d;
  const auto low = [](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0,
                      core::TimeNs t1) {
    add_box(p, rng, {8.0, 2.0, -1.1}, {8.3, 2.35, -0.9}, 40, 20, t0, t1);
  };
  const auto found = run(d, 4, low);
  REQUIRE(found);
  CHECK((found->position - Eigen::Vector3d(8.15, 2.175, -1.0)).norm() < 0.1);
  CHECK(d.counters().rejected_neighbours == 0);
}

TEST_CASE("UAV-sized fragments of a tall sparsely sampled object are not a UAV") {
  detect::BuiltinDetector d;
  // A person far away: torso, chest, head sampled so sparsely that they are separate clusters
  // (0.23 m apart), each of a UAV's size, standing on unseen legs; their voxels join into one
  // group 1.4 m tall.
  const auto person = [](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0,
                         core::TimeNs t1) {
    for (int i = 0; i < 4; ++i) {
      const double z = -1.0 + 0.38 * i;
      add_box(p, rng, {15.0, -3.0, z}, {15.3, -2.7, z + 0.15}, 30, 45, t0, t1);
    }
  };
  CHECK_FALSE(run(d, 10, person));
  CHECK(d.counters().rejected_tall > 0);
  // The last image's four fragments, each named with why it was rejected.
  REQUIRE(d.rejected().size() == 4);
  for (const auto& r : d.rejected()) CHECK(r.why == detect::Rejection::tall);
  // The same fragments with a group limit above the column's height: each one is a candidate.
  detect::BuiltinDetectorConfig loose;
  loose.max_group_height_m = 2.0;
  detect::BuiltinDetector l(loose);
  l.detect(scene(0, person));
  CHECK(l.candidates().size() == 4);
  CHECK(l.counters().rejected_tall == 0);
}

TEST_CASE("a blob right next to a wall is not taken") {
  detect::BuiltinDetector d;
  const auto fragment = [](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0,
                           core::TimeNs t1) {
    add_box(p, rng, {24.5, 0.0, 0.5}, {24.75, 0.3, 0.7}, 40, 100, t0, t1);  // 0.25 m off the wall
  };
  CHECK_FALSE(run(d, 10, fragment));
}

namespace {
// A UAV crossing at 8 m/s whose few returns come in five bursts over the image's 0.3 s: the
// bursts lie 0.5 m apart along its path, fragments too small and too far apart to cluster.
// still: five such fragments that stay where they are, each seen early, midway and late.
Objects fast_streak(bool still = false) {
  return [still](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0, core::TimeNs) {
    std::uniform_real_distribution<double> jitter(-0.1, 0.1);
    for (int b = 0; b < 5; ++b)
      for (int j = 0; j < 3; ++j) {
        const core::TimeNs t =
            still ? t0 + 50'000'000 + j * 100'000'000 : t0 + b * 62'500'000 + j * 2'000'000;
        const double y = still ? -4.0 + 0.5 * b : -4.0 + 8.0 * core::to_seconds(t);
        p.push_back(
            detect_test::point(12.0 + jitter(rng), y + jitter(rng), 0.3 + jitter(rng), 20, t));
      }
  };
}
}  // namespace

TEST_CASE("a fast UAV's fragmented streak is one candidate moving at its speed") {
  detect::BuiltinDetector d;
  const auto found = run(d, 4, fast_streak());
  REQUIRE(found);
  CHECK(d.counters().streaks > 0);
  CHECK((found->velocity - Eigen::Vector3d(0.0, 8.0, 0.0)).norm() < 1.5);
  // Where the UAV is at the image's time.
  const double t1 = core::to_seconds(static_cast<core::TimeNs>(d.counters().images + 2) * kScan);
  CHECK((found->position - Eigen::Vector3d(12.0, -4.0 + 8.0 * t1, 0.3)).norm() < 0.3);
}

TEST_CASE("streak fragments are not joined when the second pass is off or nothing moves") {
  detect::BuiltinDetectorConfig off;
  off.streak_tolerance_m = 0.0;
  detect::BuiltinDetector d(off);
  CHECK_FALSE(run(d, 6, fast_streak()));
  CHECK(d.counters().streaks == 0);
  detect::BuiltinDetector still;
  CHECK_FALSE(run(still, 6, fast_streak(true)));
  CHECK(still.counters().streaks == 0);
}

namespace {
// A far UAV (Eq. 5: about 0.1 returns per scan at 34 m): one return every 0.1 s from t = 0.8 s
// (after the static scene has learnt for 0.5 s), flying at 4 m/s towards the sensor;
// each image of 0.3 s holds three. with_company: the same returns 0.8 m lower as well, as a far
// person's head and shoulders move together.
constexpr double kSparseFrom = 0.8;
Eigen::Vector3d sparse_uav_at(double t) { return {22.0 - 4.0 * t, 2.0, 0.5}; }
Objects sparse_uav(bool with_company = false) {
  return [with_company](std::vector<core::Point>& p, std::mt19937&, core::TimeNs t0,
                        core::TimeNs t1) {
    std::mt19937 rng(3);  // the same jitter for a return in every image that holds it
    std::uniform_real_distribution<double> jitter(-0.1, 0.1);
    for (int j = 0; j < 40; ++j) {
      const core::TimeNs t = static_cast<core::TimeNs>((kSparseFrom + 0.1 * j) * 1e9) + 50'000'000;
      const Eigen::Vector3d at = sparse_uav_at(core::to_seconds(t));
      const Eigen::Vector3d e(jitter(rng), jitter(rng), jitter(rng));
      if (t <= t0 || t > t1) continue;
      p.push_back(detect_test::point(at.x() + e.x(), at.y() + e.y(), at.z() + e.z(), 20, t));
      if (with_company)
        p.push_back(
            detect_test::point(at.x() - e.x(), at.y() - e.y(), at.z() - 0.8 - e.z(), 45, t));
    }
  };
}
detect::BuiltinDetectorConfig quick_learning() {
  detect::BuiltinDetectorConfig c;
  c.background_after_s = 0.5;
  return c;
}
}  // namespace

TEST_CASE("a far UAV's few returns over a second are found as a sparse track") {
  detect::BuiltinDetector d(quick_learning());
  std::optional<detect::Detection> found;
  int k = 0;
  for (; k < 20 && !found; ++k) found = d.detect(scene(k, sparse_uav()));
  REQUIRE(found);
  CHECK(d.counters().sparse_tracks > 0);
  CHECK(d.counters().streaks == 0);  // never more than three returns in an image
  // The first return at 0.85 s, the eighth at 1.55 s: a track in the image ending 1.6 s,
  // confirmed by the next.
  const double t1 = core::to_seconds(static_cast<core::TimeNs>(k - 1 + 3) * kScan);
  CHECK(t1 == Approx(1.7));
  CHECK((found->position - sparse_uav_at(t1)).norm() < 0.15);
  CHECK((found->velocity - Eigen::Vector3d(-4.0, 0.0, 0.0)).norm() < 0.5);
  CHECK(found->cluster_points >= 8);
  CHECK(found->box.rect.area() > 0);
}

TEST_CASE("sparse returns are not a UAV with the sparse pass off or with company moving along") {
  detect::BuiltinDetectorConfig off = quick_learning();
  off.sparse.window_s = 0.0;
  detect::BuiltinDetector d(off);
  CHECK_FALSE(run(d, 20, sparse_uav()));
  CHECK(d.counters().sparse_tracks == 0);
  detect::BuiltinDetectorConfig wide = quick_learning();
  wide.isolation_m = 1.0;  // the company 0.8 m below is within it
  detect::BuiltinDetector alone(wide), accompanied(wide);
  CHECK(run(alone, 20, sparse_uav()));
  CHECK_FALSE(run(accompanied, 20, sparse_uav(true)));
  CHECK(accompanied.counters().sparse_tracks > 0);
  CHECK(accompanied.counters().rejected_neighbours > 0);
}

TEST_CASE("a sparsely sampled static surface seen while the model learnt gives no sparse track") {
  // A box's top seen edge-on: three returns every 0.1 s anywhere on 2 x 1.2 m, from the start.
  // Too sparse for its voxels to be static background, but seen again and again while learning.
  const auto top = [](std::vector<core::Point>& p, std::mt19937&, core::TimeNs t0,
                      core::TimeNs t1) {
    for (int j = 0; j < 3 * 80; ++j) {
      const core::TimeNs t = core::TimeNs{j} * 33'333'333 + 10'000'000;
      if (t <= t0 || t > t1) continue;
      std::mt19937 rng(static_cast<unsigned>(j));  // a return's place: the same in every image
      std::uniform_real_distribution<double> u(0.0, 1.0);
      p.push_back(detect_test::point(15.0 + 2.0 * u(rng), -4.0 + 1.2 * u(rng), -0.5, 75, t));
    }
  };
  detect::BuiltinDetector d;  // the default: background used after 3 s
  CHECK_FALSE(run(d, 70, top));
  CHECK(d.counters().sparse_tracks == 0);
}

TEST_CASE("a candidate that jumps between images is not confirmed") {
  detect::BuiltinDetector d;
  int k = 0;
  const auto jumping = [&k](std::vector<core::Point>& p, std::mt19937& rng, core::TimeNs t0,
                            core::TimeNs t1) {
    const double y = (k++ % 2 == 0) ? 3.0 : -3.0;
    add_box(p, rng, {12.0, y, 0.0}, {12.3, y + 0.4, 0.2}, 40, 20, t0, t1);
  };
  CHECK_FALSE(run(d, 6, jumping));
  CHECK(d.counters().unconfirmed > 0);
}

TEST_CASE("built-in detector configuration errors name the parameter") {
  detect::BuiltinDetectorConfig c;
  c.cluster.tolerance_m = 0.0;
  c.confirm_images = 0;
  c.max_group_height_m = 0.5;   // below uav.max_height_m (0.6): every UAV would be rejected
  c.streak_tolerance_m = -1.0;  // 0 (off) or at least the cluster tolerance
  c.sparse.tolerance_m = 0.0;
  const auto e = detect::validate(c);
  REQUIRE(e.size() == 5);
  CHECK(e[0].parameter == "cluster.tolerance_m");
  CHECK(e[1].parameter == "max_group_height_m");
  CHECK(e[2].parameter == "streak_tolerance_m");
  CHECK(e[3].parameter == "sparse.tolerance_m");
  CHECK(e[4].parameter == "confirm_images");
}
