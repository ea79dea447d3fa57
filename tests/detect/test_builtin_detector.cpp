// The built-in detector: a UAV-sized cluster in free space is taken, also 0.5 m above the floor;
// a person standing on the floor, a far person sampled into separate fragments, a box on the
// floor and a blob next to a wall are not; a fast UAV's fragmented streak is joined by the second
// pass; confirmation over two images.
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
  const auto e = detect::validate(c);
  REQUIRE(e.size() == 4);
  CHECK(e[0].parameter == "cluster.tolerance_m");
  CHECK(e[1].parameter == "max_group_height_m");
  CHECK(e[2].parameter == "streak_tolerance_m");
  CHECK(e[3].parameter == "confirm_images");
}
