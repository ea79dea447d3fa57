// Evaluation against motion capture in a bag: one simulated track written as pcap with its truth in
// the sensor frame, and as a bag of CustomMsg (python3-rosbag) whose truth topic holds the same
// truth moved into a world frame by a known transform.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>

#include "circle_track.hpp"
#include "eval_manifest.hpp"
#include "eval_runner.hpp"
#include "temp_dir.hpp"

using namespace uavtrack;
using namespace uavtrack::eval;

namespace {

const char* kTopic = "/vrpn_client_node/uav/pose";

// World to sensor: 30 degrees about z, then (3, -2, 1) m.
core::RigidTransform world_to_sensor() {
  core::RigidTransform t;
  t.rotation = Eigen::AngleAxisd(30.0 * 3.14159265358979323846 / 180.0, Eigen::Vector3d::UnitZ())
                   .toRotationMatrix();
  t.translation = {3.0, -2.0, 1.0};
  return t;
}

struct Recordings {
  TempDir dir{"eval-recordings"};
  Recordings() {
    write_circle_track(dir);
    const Eigen::Quaterniond q(world_to_sensor().rotation);
    char t[200];
    std::snprintf(t, sizeof t, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g", 3.0, -2.0, 1.0, q.x(),
                  q.y(), q.z(), q.w());
    const std::string cmd = std::string(UAVTRACK_DEBIAN_PYTHON) + " '" +
                            UAVTRACK_PCAP_TO_BAG_SCRIPT + "' '" + dir.file("c.pcap") + "' '" +
                            dir.file("c.bag") + "' 100 bz2 '" + dir.file("c.gt.tum") + "' " +
                            kTopic + " " + t;
    REQUIRE(std::system(cmd.c_str()) == 0);
  }
};

EvalRun evaluate(const std::vector<EvalCapture>& captures) {
  EvalRequest q;
  q.captures = captures;
  q.methods = {"ekf"};
  q.base.tracker = circle_track_tracker();
  q.jobs = 2;
  q.progress = false;
  return run_eval(q);
}

}  // namespace

TEST_CASE("motion capture in a bag: the fitted transform recovers the known one, RMSE both ways") {
  const Recordings r;
  EvalCapture pcap{"pcap", r.dir.file("c.pcap"), r.dir.file("c.gt.tum")};
  EvalCapture fitted{"fitted", r.dir.file("c.bag"), ""};
  fitted.truth_topic = kTopic;
  fitted.init = Eigen::Vector3d(14.0, 0.0, 1.5);  // no transform: the truth cannot give the start
  EvalCapture given = fitted;
  given.name = "given";
  given.init.reset();
  given.truth_transform = world_to_sensor();
  const EvalRun run = evaluate({pcap, fitted, given});
  INFO(format_alignment(run.results));
  REQUIRE(run.errors.empty());
  REQUIRE(run.results.tracks.size() == 3);
  const auto method = [&](const std::string& track) {
    for (const auto& t : run.results.tracks)
      if (t.name == track) return t.methods.at("ekf");
    FAIL("no track " << track);
    return MethodResult{};
  };
  const MethodResult p = method("pcap"), f = method("fitted"), g = method("given");
  CHECK_FALSE(p.alignment);  // the simulator's truth is in the sensor frame already
  REQUIRE(f.alignment);
  REQUIRE(g.alignment);
  // Both topics arrive 2 ms after their time on the bag's clock: the offset is exact.
  CHECK(f.alignment->offset_ns == 0);
  CHECK_THAT(f.alignment->offset_source, Catch::Contains("receive times"));
  REQUIRE(f.alignment->fitted);
  const core::RigidTransform& found = f.alignment->fitted->transform;
  CHECK((found.translation - world_to_sensor().translation).norm() < 0.05);
  const Eigen::AngleAxisd diff(found.rotation.transpose() * world_to_sensor().rotation);
  CHECK(std::abs(diff.angle()) < 0.5 * 3.14159265358979323846 / 180.0);
  CHECK_FALSE(f.alignment->given_error);
  CHECK(f.error.rmse_m == f.alignment->fitted_error.rmse_m);  // no transform: the fitted one
  // With the transform given: the same RMSE as the pcap against its sensor-frame truth.
  REQUIRE(g.alignment->given_error);
  CHECK(g.error.rmse_m == g.alignment->given_error->rmse_m);
  CHECK(std::abs(g.error.rmse_m - p.error.rmse_m) < 0.001);
  CHECK_FALSE(g.error.not_available());
  // A fitted transform absorbs biases: never worse than the given one.
  CHECK(g.alignment->fitted_error.rmse_m <= g.alignment->given_error->rmse_m + 1e-9);
  CHECK_THAT(format_alignment(run.results), Catch::Contains("RMSE, fitted transform (m)") &&
                                                Catch::Contains("RMSE, given transform (m)") &&
                                                Catch::Contains("| given |"));
}

TEST_CASE("a manifest lists recordings of any kind relative to itself, errors name the line") {
  TempDir dir("eval-manifest");
  std::ofstream(dir.file("m.yaml")) << "recordings:\n"
                                       "  - file: flights/a.bag\n"
                                       "    truth_topic: /vrpn_client_node/uav/pose\n"
                                       "    truth_transform: [3, -2, 1, 0, 0, 0, 1]\n"
                                       "    time_offset: 0.25\n"
                                       "  - file: b.pcap\n"
                                       "    name: bee\n"
                                       "    truth: b.gt.tum\n"
                                       "    init: [14, 0, 1.5]\n";
  const CaptureList list = read_manifest(dir.file("m.yaml"));
  REQUIRE(list.error.empty());
  REQUIRE(list.captures.size() == 2);
  const EvalCapture& a = list.captures[0];
  CHECK(a.name == "a");
  CHECK(a.pcap == (dir.path / "flights/a.bag").string());
  CHECK(a.truth_topic == "/vrpn_client_node/uav/pose");
  REQUIRE(a.truth_transform);
  CHECK(a.truth_transform->translation == Eigen::Vector3d(3, -2, 1));
  CHECK(a.time_offset_ns == 250'000'000);
  CHECK(list.captures[1].name == "bee");
  CHECK(list.captures[1].truth == dir.file("b.gt.tum"));
  CHECK(list.captures[1].init == Eigen::Vector3d(14, 0, 1.5));

  std::ofstream(dir.file("bad.yaml")) << "recordings:\n  - file: a.bag\n    truth: a.tum\n"
                                         "    colour: red\n";
  CHECK_THAT(read_manifest(dir.file("bad.yaml")).error,
             Catch::Contains("bad.yaml:4: colour: unknown key"));
  std::ofstream(dir.file("bad.yaml")) << "recordings:\n  - file: a.bag\n";
  CHECK_THAT(read_manifest(dir.file("bad.yaml")).error,
             Catch::Contains("bad.yaml:2: truth: give either truth"));
  std::ofstream(dir.file("bad.yaml")) << "recordings:\n  - file: a.bag\n    truth: a.tum\n"
                                         "    truth_transform: [1, 2]\n";
  CHECK_THAT(read_manifest(dir.file("bad.yaml")).error,
             Catch::Contains("bad.yaml:4: truth_transform: expected a list of 7 or 16 numbers"));
}
