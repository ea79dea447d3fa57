// Configuration of automatic initialisation: init_mode detect is accepted, the detect keys are
// read and checked, and the pipeline's detection settings follow them.
#include <catch2/catch.hpp>

#include "daemon_config.hpp"
#include "detection_config.hpp"

using namespace uavtrack;
using config::InitMode;

TEST_CASE("init_mode detect is the default and is accepted") {
  CHECK(config::DaemonConfig{}.track.init_mode == InitMode::detect);
  const auto r =
      config::parse_config("track:\n  init_mode: detect\n  reacquire: false\n", "d.yaml");
  REQUIRE(r.ok());
  const auto d = config::detection_config(r.config);
  CHECK(d.enabled);
  CHECK_FALSE(d.reacquire);
}

TEST_CASE("init_mode command or position leaves the detector off") {
  const auto r = config::parse_config("track:\n  init_mode: command\n", "d.yaml");
  REQUIRE(r.ok());
  CHECK_FALSE(config::detection_config(r.config).enabled);
}

TEST_CASE("detect keys are read into the detection settings") {
  const auto r = config::parse_config(
      "detect:\n  integrate_scans: 20\n  every_scans: 5\n  image:\n    width: 512\n"
      "  cluster:\n    min_points: 12\n  uav:\n    max_size_m: 0.8\n    min_clearance_m: 0.3\n"
      "  builtin:\n    confirm_images: 3\n    max_group_height_m: 1.5\n"
      "    streak_tolerance_m: 0.8\n    streak_min_speed_mps: 4\n"
      "    sparse:\n      window_s: 1.5\n      min_points: 10\n      tolerance_m: 0.25\n"
      "      min_span_s: 0.6\n      max_speed_mps: 12\n      max_points: 300\n",
      "d.yaml");
  REQUIRE(r.ok());
  const auto d = config::detection_config(r.config);
  CHECK(d.integrate_scans == 20);
  CHECK(d.every_scans == 5);
  CHECK(d.image.width == 512);
  CHECK(d.builtin.cluster.min_points == 12);
  CHECK(d.builtin.uav.max_size_m == Approx(0.8));
  CHECK(d.builtin.min_clearance_m == Approx(0.3));
  CHECK(d.builtin.confirm_images == 3);
  CHECK(d.builtin.max_group_height_m == Approx(1.5));
  CHECK(d.builtin.streak_tolerance_m == Approx(0.8));
  CHECK(d.builtin.streak_min_speed_mps == Approx(4.0));
  CHECK(d.builtin.sparse.window_s == Approx(1.5));
  CHECK(d.builtin.sparse.min_points == 10);
  CHECK(d.builtin.sparse.tolerance_m == Approx(0.25));
  CHECK(d.builtin.sparse.min_span_s == Approx(0.6));
  CHECK(d.builtin.sparse.max_speed_mps == Approx(12.0));
  CHECK(d.builtin.sparse.max_points == 300);
}

TEST_CASE("a bad sparse-track value names its key") {
  const auto r = config::parse_config("detect:\n  builtin:\n    sparse:\n      min_span_s: 5\n",
                                      "d.yaml");  // window_s is 1
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.describe(), Catch::Contains("detect.builtin.sparse.min_span_s"));
}

TEST_CASE("bad detect values name the key and the allowed range") {
  const auto r = config::parse_config(
      "detect:\n  image:\n    max_range_m: -3\n  uav:\n    min_size_m: 0.5\n    max_size_m: 0.2\n",
      "d.yaml");
  REQUIRE_FALSE(r.ok());
  const std::string text = r.describe();
  CHECK_THAT(text, Catch::Contains("detect.image.max_range_m"));
  CHECK_THAT(text, Catch::Contains("detect.uav.max_size_m"));
  const auto bad = config::parse_config("detect:\n  every_scans: 0\n", "d.yaml");
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.describe(), Catch::Contains("detect.every_scans"));
  // A group limit below the UAV's own height would reject every UAV.
  const auto low = config::parse_config(
      "detect:\n  uav:\n    max_height_m: 0.6\n  builtin:\n    max_group_height_m: 0.4\n",
      "d.yaml");
  REQUIRE_FALSE(low.ok());
  CHECK_THAT(low.describe(), Catch::Contains("detect.builtin.max_group_height_m"));
}
