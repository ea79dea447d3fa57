// The search for a far UAV's track among sparse points: a straight track of a handful of points
// is found among scattered ones, placed and timed right; too few points, too short a span, too
// fast or no recent point give no track; two tracks come out disjoint, the larger first.
#include <catch2/catch.hpp>
#include <random>

#include "uavtrack/detect/sparse_track.hpp"

using namespace uavtrack::detect;

namespace {
// n points of the track p(t) = p0 + v t at times from t_first to t_last, each moved by up to
// jitter_m along every axis (a UAV's returns come from anywhere on its body).
void add_track(std::vector<TimedPoint>& out, std::mt19937& rng, const Eigen::Vector3d& p0,
               const Eigen::Vector3d& v, int n, double t_first, double t_last,
               double jitter_m = 0.1) {
  std::uniform_real_distribution<double> j(-jitter_m, jitter_m);
  for (int i = 0; i < n; ++i) {
    const double t = t_first + (t_last - t_first) * i / (n - 1);
    out.push_back({p0 + v * t + Eigen::Vector3d(j(rng), j(rng), j(rng)), t});
  }
}

// n points scattered in a 20 m cube at times from t_first to 0.
void add_scatter(std::vector<TimedPoint>& out, std::mt19937& rng, int n, double t_first = -1.0) {
  std::uniform_real_distribution<double> x(10.0, 30.0), y(-10.0, 10.0), t(t_first, 0.0);
  for (int i = 0; i < n; ++i) out.push_back({Eigen::Vector3d(x(rng), y(rng), y(rng)), t(rng)});
}

const Eigen::Vector3d kStart(30.0, 0.8, 0.3);  // at t = 0
const Eigen::Vector3d kVelocity(-4.0, -0.1, 0.0);
}  // namespace

TEST_CASE("ten returns of a far UAV over a second make one track among scattered points") {
  std::mt19937 rng(7);
  std::vector<TimedPoint> pts;
  add_scatter(pts, rng, 60);
  add_track(pts, rng, kStart, kVelocity, 10, -0.95, -0.02);
  const auto tracks = find_sparse_tracks(pts, SparseTrackConfig{}, UavSizeConfig{});
  REQUIRE(tracks.size() == 1);
  const SparseTrack& t = tracks.front();
  CHECK(t.members.size() == 10);
  for (std::uint32_t i : t.members) CHECK(i >= 60);  // the track's own points only
  CHECK((t.position - kStart).norm() < 0.15);
  CHECK((t.velocity - kVelocity).norm() < 0.5);
  CHECK(t.span_s == Approx(0.93).margin(1e-9));
  CHECK(t.rms_m < 0.15);
  CHECK(t.extent.maxCoeff() <= 0.3);
}

TEST_CASE("a hovering UAV's sparse returns are a track of no speed") {
  std::mt19937 rng(8);
  std::vector<TimedPoint> pts;
  add_track(pts, rng, kStart, Eigen::Vector3d::Zero(), 9, -0.9, -0.1);
  const auto tracks = find_sparse_tracks(pts, SparseTrackConfig{}, UavSizeConfig{});
  REQUIRE(tracks.size() == 1);
  CHECK(tracks.front().velocity.norm() < 0.5);
  CHECK((tracks.front().position - kStart).norm() < 0.15);
}

TEST_CASE("no track from too few points, too short a span, too fast or no recent point") {
  std::mt19937 rng(9);
  const SparseTrackConfig c;  // 8 points over 0.4 s at most 15 m/s, one in the last 0.3 s
  std::vector<TimedPoint> pts;
  SECTION("seven points") { add_track(pts, rng, kStart, kVelocity, 7, -0.9, -0.05); }
  SECTION("ten points within 0.3 s") { add_track(pts, rng, kStart, kVelocity, 10, -0.3, -0.0); }
  SECTION("20 m/s") {
    add_track(pts, rng, kStart, Eigen::Vector3d(-20.0, 0.0, 0.0), 10, -0.9, -0.05);
  }
  SECTION("the newest point 0.4 s old") { add_track(pts, rng, kStart, kVelocity, 10, -1.0, -0.4); }
  SECTION("larger than the UAV once moved back") {
    add_track(pts, rng, kStart, kVelocity, 10, -0.9, -0.05);
    add_track(pts, rng, kStart + Eigen::Vector3d(0.0, 1.5, 0.0), kVelocity, 10, -0.9, -0.05);
    SparseTrackConfig wide = c;
    wide.tolerance_m = 1.0;  // one track of both rows, 1.5 m wide: no UAV
    CHECK(find_sparse_tracks(pts, wide, UavSizeConfig{}).empty());
    return;
  }
  CHECK(find_sparse_tracks(pts, c, UavSizeConfig{}).empty());
  SparseTrackConfig off = c;
  off.window_s = 0.0;
  add_track(pts, rng, kStart, kVelocity, 12, -0.9, -0.05);  // a good track, but the search is off
  CHECK(find_sparse_tracks(pts, off, UavSizeConfig{}).empty());
}

TEST_CASE("two tracks come out disjoint, the one with more points first") {
  std::mt19937 rng(10);
  std::vector<TimedPoint> pts;
  const Eigen::Vector3d other(20.0, -5.0, 1.0), other_v(0.0, 3.0, 0.0);
  add_track(pts, rng, other, other_v, 9, -0.8, -0.1);
  add_track(pts, rng, kStart, kVelocity, 12, -0.9, -0.05);
  const auto tracks = find_sparse_tracks(pts, SparseTrackConfig{}, UavSizeConfig{});
  REQUIRE(tracks.size() == 2);
  CHECK(tracks[0].members.size() == 12);
  CHECK((tracks[0].position - kStart).norm() < 0.15);
  CHECK(tracks[1].members.size() == 9);
  CHECK((tracks[1].position - other).norm() < 0.15);
  for (std::uint32_t i : tracks[0].members)
    CHECK(std::find(tracks[1].members.begin(), tracks[1].members.end(), i) ==
          tracks[1].members.end());
}

TEST_CASE("only the newest max_points are searched") {
  std::mt19937 rng(11);
  std::vector<TimedPoint> pts;
  add_track(pts, rng, kStart, kVelocity, 10, -0.95, -0.02);
  add_scatter(pts, rng, 40, -0.25);  // all newer than the track's first seven points
  SparseTrackConfig c;
  c.max_points = 45;  // the 40 scattered points and the track's newest 5 only
  CHECK(find_sparse_tracks(pts, c, UavSizeConfig{}).empty());
  CHECK(find_sparse_tracks(pts, SparseTrackConfig{}, UavSizeConfig{}).size() == 1);
}

TEST_CASE("sparse track configuration errors name the parameter") {
  SparseTrackConfig c;
  c.min_points = 2;
  c.min_span_s = 2.0;  // longer than the window
  c.max_speed_mps = 0.0;
  const auto e = validate(c);
  REQUIRE(e.size() == 3);
  CHECK(e[0].parameter == "min_points");
  CHECK(e[1].parameter == "min_span_s");
  CHECK(e[2].parameter == "max_speed_mps");
}
