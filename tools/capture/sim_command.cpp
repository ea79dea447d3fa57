#include "sim_command.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

#include "suite_command.hpp"
#include "synthetic_capture.hpp"

namespace uavtrack::capture {

namespace {
struct Scenario {
  SyntheticCaptureSpec spec;
  Eigen::Vector3d start;
  Eigen::Vector3d start_velocity;
};

// The scenarios behind pcap_samples/: a UAV-sized disc among clutter blobs, a ground plane and a
// far wall.
bool make_scenario(const std::string& name, Scenario& s) {
  s.spec.stream.background_points = 2000;
  s.start_velocity.setZero();
  if (name == "circle") {  // 5 m/s on a 5 m circle, 4-14 m from the sensor
    for (double a = 0.0; a < 6.28; a += 0.8)
      s.spec.stream.clutter.emplace_back(9.0 + 5.7 * std::cos(a), 5.7 * std::sin(a), 1.5);
    s.spec.trajectory = synthetic::circle({9.0, 0.0, 1.5}, 5.0, 5.0);
  } else if (name == "pass") {  // a straight pass at 8 m/s, 8 m in front of the sensor
    for (double y = -8.0; y <= 8.0; y += 2.0) s.spec.stream.clutter.emplace_back(8.8, y, 2.0);
    s.spec.trajectory = synthetic::straight({8.0, -8.0, 2.0}, {0.0, 8.0, 0.0});
    s.start_velocity = {0.0, 8.0, 0.0};
  } else if (name == "hover") {  // nearly still at 10 m
    s.spec.trajectory = synthetic::circle({10.0, 0.0, 1.0}, 0.05, 0.05);
  } else {
    return false;
  }
  s.start = s.spec.trajectory(0.0);
  return true;
}

struct SimArgs {
  std::string scenario = "circle";
  double seconds = 2.0;
  std::uint64_t seed = 1;
  std::string out;
  std::string truth;
};

int run(const SimArgs& a) {
  Scenario s;
  if (!make_scenario(a.scenario, s)) return 2;
  s.spec.seconds = a.seconds;
  s.spec.stream.seed = a.seed;
  const std::string truth = a.truth.empty() ? a.out + ".gt.tum" : a.truth;
  const SyntheticCaptureResult r = write_synthetic_capture(s.spec, a.out, truth);
  if (!r.ok) {
    std::fprintf(stderr, "uavtrack sim: %s\n", r.error.c_str());
    return 2;
  }
  std::printf("wrote %s (%llu packets, %.1f s) and %s (%llu poses)\n", a.out.c_str(),
              static_cast<unsigned long long>(r.packets), a.seconds, truth.c_str(),
              static_cast<unsigned long long>(r.truth_lines));
  std::printf("start of the track: --init %.3f,%.3f,%.3f --init-velocity %.3f,%.3f,%.3f\n",
              s.start.x(), s.start.y(), s.start.z(), s.start_velocity.x(), s.start_velocity.y(),
              s.start_velocity.z());
  return 0;
}
}  // namespace

void add_sim_command(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  auto suite = std::make_shared<SuiteRunArgs>();
  CLI::App* c = app.add_subcommand(
      "sim",
      "Write a synthetic scenario, or every track of a suite file (--suite), as Horizon captures "
      "(pcap) with their ground truth (TUM)");
  CLI::Option* scenario = c->add_option("--scenario", args->scenario, "Scenario")
                              ->check(CLI::IsMember({"circle", "pass", "hover"}))
                              ->capture_default_str();
  CLI::Option* suite_file =
      c->add_option("--suite", suite->suite,
                    "Suite file (YAML): writes OUT/NAME.pcap, .gt.tum and .info.json per track")
          ->check(CLI::ExistingFile)
          ->excludes(scenario);
  c->add_option("--track", suite->track, "With --suite: only this track")->needs(suite_file);
  c->add_option("--jobs", suite->jobs, "With --suite: tracks simulated at once")
      ->check(CLI::Range(1, 64))
      ->needs(suite_file)
      ->capture_default_str();
  c->add_option("--seconds", args->seconds, "Duration")
      ->check(CLI::Range(0.05, 600.0))
      ->capture_default_str();
  CLI::Option* seed =
      c->add_option("--seed", args->seed,
                    "Seed: the same seed writes the same bytes (with --suite: the suite's)")
          ->capture_default_str();
  c->add_option("--out", args->out, "Capture to write (pcap); with --suite, the directory")
      ->required();
  // --truth is an input everywhere else (replay, eval, calibrate): the file written is --truth-out.
  c->add_option("--truth-out", args->truth, "Ground truth to write (default: OUT.gt.tum)")
      ->excludes(suite_file);
  c->callback([args, suite, suite_file, seed] {
    if (*suite_file) suite->out_dir = args->out;
    if (*suite_file && *seed) suite->seed = args->seed;
    const int code = *suite_file ? run_suite(*suite) : run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::capture
