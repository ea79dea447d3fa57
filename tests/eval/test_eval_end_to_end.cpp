#include <catch2/catch.hpp>
#include <filesystem>

#include "eval_json.hpp"
#include "eval_plots.hpp"
#include "eval_runner.hpp"
#include "eval_tables.hpp"
#include "replay.hpp"
#include "synthetic_capture.hpp"
#include "temp_dir.hpp"

using namespace uavtrack;
using namespace uavtrack::eval;

namespace {
// A 1.5 s capture of a 5 m/s circle among clutter, with its ground truth.
void write_suite(const TempDir& dir) {
  capture::SyntheticCaptureSpec spec;
  spec.stream.seed = 11;
  spec.stream.background_points = 1000;
  for (double a = 0.0; a < 6.28; a += 0.8)
    spec.stream.clutter.emplace_back(9.0 + 5.7 * std::cos(a), 5.7 * std::sin(a), 1.5);
  spec.trajectory = synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0);
  spec.seconds = 1.5;
  REQUIRE(capture::write_synthetic_capture(spec, dir.file("circle.pcap"), dir.file("circle.gt.tum"))
              .ok);
}
}  // namespace

TEST_CASE("eval over a short capture: replay's numbers, tables, JSON and plots") {
  TempDir dir("eval-e2e");
  write_suite(dir);
  EvalRequest q;
  q.captures = find_suite(dir.path.string()).captures;
  REQUIRE(q.captures.size() == 1);
  q.methods = {"const-5", "const-50", "kf", "ekf"};
  q.jobs = 2;
  q.progress = false;
  q.keep_estimates = {"ekf", "kf", "const-5", "const-50"};
  const EvalRun run = run_eval(q);
  REQUIRE(run.errors.empty());
  CHECK(run.replays == 4);
  CHECK(run.jobs == 2);
  REQUIRE(run.results.tracks.size() == 1);
  const TrackResult& t = run.results.tracks[0];
  CHECK(t.name == "circle");
  CHECK(t.turn_rate_radps == Approx(1.0).epsilon(0.05));
  REQUIRE(t.methods.size() == 4);
  const MethodResult& ekf = t.methods.at("ekf");
  CHECK(ekf.states == 150);
  REQUIRE(ekf.rmse());
  CHECK(*ekf.rmse() < 0.1);
  CHECK(ekf.error.completeness > 0.95);
  CHECK(ekf.estimates.size() == ekf.error.matched);

  // The same numbers as `uavtrack replay` started at the same place.
  const KnownStart s = known_start(q.captures[0], {});
  replay::ReplayRequest r;
  r.capture = q.captures[0].pcap;
  r.truth = q.captures[0].truth;
  r.init = s.position;
  r.init_velocity = s.velocity;
  r.progress = false;
  r.pipeline.tracker.model = core::MotionModel::ekf_ctrv;
  const replay::ReplayResult direct = replay::run_replay(r);
  REQUIRE(direct.error_vs_truth);
  CHECK(direct.error_vs_truth->rmse_m == ekf.error.rmse_m);
  CHECK(direct.error_vs_truth->matched == ekf.error.matched);

  const std::string tables = format_tables(run.results);
  CHECK_THAT(tables, Catch::Contains("| circle |") && Catch::Contains("Table II"));
  const std::string json = to_json(run.results);
  CHECK_THAT(json, Catch::Contains("\"circle\": {") && Catch::Contains("\"const-50\": {"));

  const std::string plots = dir.file("plots");
  const PlotOutcome p = write_plots(run.results, plots);
  REQUIRE(p.error.empty());
  REQUIRE(p.written.size() == 3);
  for (const auto& f : p.written) {
    INFO(f);
    CHECK(std::filesystem::file_size(f) > 5000);  // a 640x480 PNG with curves
  }
}

TEST_CASE("plot script: views, the plotted methods, quoted paths") {
  TrackResult t{"o'hare", 1.0, 0.0, {}, {}};
  const std::string s = plot_script(t, {"ekf", "const-5"}, "/d", "/out");
  CHECK_THAT(s, Catch::Contains("set output '/out/o''hare-top.png'"));
  CHECK_THAT(s, Catch::Contains("'/d/m-const-5.dat' using 1:6"));
  CHECK_THAT(s, Catch::Contains("using 5:4"));
  CHECK(plotted_methods({"const-50", "kf-ast", "const-5", "ekf-paper", "imm"}) ==
        std::vector<std::string>{"imm", "ekf-paper", "const-5"});
  CHECK(gnuplot_quote("a'b") == "'a''b'");
}
