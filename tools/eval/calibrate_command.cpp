#include "calibrate_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "eval_config_file.hpp"
#include "eval_methods.hpp"
#include "eval_runner.hpp"
#include "uavtrack/core/body_offset_fit.hpp"

namespace uavtrack::eval {

namespace {

struct CalibrateArgs {
  std::string capture;
  std::string truth;
  config::CommandConfigArgs config;
  std::string method = "imm";
  std::string topic;
  double max_time_offset_s = 0.25;
};

int run(const CalibrateArgs& a) {
  std::string truth = a.truth;
  const std::filesystem::path capture(a.capture);
  const std::string name = capture.stem().string();
  if (truth.empty()) truth = (capture.parent_path() / (name + ".gt.tum")).string();
  if (!std::filesystem::exists(truth)) {
    std::fprintf(stderr, "uavtrack calibrate: --truth %s: no such file (TUM, sensor frame)\n",
                 truth.c_str());
    return 2;
  }
  if (!is_method(a.method)) {
    std::fprintf(stderr, "uavtrack calibrate: --method %s: not a method of uavtrack eval\n",
                 a.method.c_str());
    return 2;
  }
  EvalRequest q;
  const std::filesystem::path info = capture.parent_path() / (name + ".info.json");
  EvalCapture c{name, a.capture, truth,
                std::filesystem::exists(info) ? info.string() : std::string{}};
  c.topic = a.topic;
  q.captures.push_back(std::move(c));
  q.methods = {a.method};
  if (a.config.given() && !apply_config_file(a.config, "uavtrack calibrate", q)) return 2;
  // The raw estimates: what the offsets are fitted to replace.
  q.base.tracker.body_offset_m = 0.0;
  q.base.tracker.body_offset_vertical_m = 0.0;
  q.keep_estimates.insert(a.method);
  q.jobs = 1;
  q.progress = false;
  const EvalRun run = run_eval(q);
  for (const auto& e : run.errors) std::fprintf(stderr, "uavtrack calibrate: %s\n", e.c_str());
  if (run.results.tracks.empty() || !run.errors.empty()) return 3;
  const TrackResult& t = run.results.tracks.front();
  const MethodResult* m = run.results.find(t, a.method);
  if (m == nullptr) return 3;
  core::BodyOffsetFitConfig fc;
  fc.max_time_offset_s = a.max_time_offset_s;
  const auto fit = core::fit_body_offset(m->estimates, t.truth, fc);
  if (!fit) {
    std::fprintf(stderr,
                 "uavtrack calibrate: %s: fewer than 10 estimates within 0.5 m of the truth: "
                 "nothing to fit (does the track start where the truth says?)\n",
                 a.capture.c_str());
    return 1;
  }
  std::printf("calibrate: %zu states of %s (%s) against %s\n", fit->states, a.method.c_str(),
              a.capture.c_str(), truth.c_str());
  std::printf("  clock offset (sensor - truth): %+.4f s\n", core::to_seconds(fit->time_offset_ns));
  std::printf("  body centre beyond the estimates: %.3f m along the line of sight, %+.3f m up\n",
              fit->radial_m, fit->vertical_m);
  std::printf("  RMSE %.3f m as estimated, %.3f m with these offsets and the clock offset\n",
              fit->rmse_before_m, fit->rmse_after_m);
  std::printf(
      "Set in the configuration (the offsets belong to the UAV and its size, the clock\n"
      "offset to this recording: uavtrack eval --time-offset):\n");
  std::printf("tracker:\n  body_offset_m: %.3f\n  body_offset_vertical_m: %.3f\n", fit->radial_m,
              fit->vertical_m);
  return 0;
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* c = app.add_subcommand(
      "calibrate",
      "Fit the body-centre offsets (and the clock offset) from a capture with ground truth");
  c->add_option("capture", args->capture, "The recording (pcap/pcapng, ROS 1 bag or .lvx)")
      ->required();
  c->add_option("--truth", args->truth,
                "Ground truth of the UAV's body centre, TUM in the sensor frame (default: "
                "X.gt.tum beside X)");
  config::add_command_config_options(*c, args->config, "the tracker whose offsets are fitted");
  c->add_option("--method", args->method, "The method of uavtrack eval that runs")
      ->capture_default_str();
  c->add_option("--topic", args->topic, "The bag's LiDAR topic (default: its only one)");
  c->add_option("--max-time-offset", args->max_time_offset_s,
                "The clock offset is searched within +- this, s")
      ->capture_default_str();
  c->callback([args] {
    const int code = run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::eval
