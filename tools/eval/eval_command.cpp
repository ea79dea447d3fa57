#include "eval_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "daemon_config.hpp"
#include "detection_config.hpp"
#include "eval_config_file.hpp"
#include "eval_findings.hpp"
#include "eval_json.hpp"
#include "eval_manifest.hpp"
#include "eval_methods.hpp"
#include "eval_plots.hpp"
#include "eval_runner.hpp"
#include "eval_tables.hpp"
#include "json_output.hpp"
#include "replay.hpp"

namespace uavtrack::eval {

namespace {
struct EvalArgs {
  std::string suite;
  std::string capture;
  std::string manifest;
  std::string truth;
  std::string topic;
  std::string truth_topic;
  std::string truth_transform;
  std::optional<double> time_offset_s;
  std::string init;
  std::string methods = "all";
  std::string start = "truth";
  unsigned jobs = 0;
  config::JsonOutput json;
  std::string markdown;
  std::string findings;
  std::string plots;
  std::string states;
  config::CommandConfigArgs config;
  bool quiet = false;
};

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (out) return true;
  std::fprintf(stderr, "uavtrack eval: %s: cannot write\n", path.c_str());
  return false;
}

int run(const EvalArgs& a) {
  EvalRequest q;
  if (!a.suite.empty() + !a.capture.empty() + !a.manifest.empty() != 1) {
    std::fprintf(
        stderr, "uavtrack eval: give one of --suite DIR, --capture FILE or --manifest FILE.yaml\n");
    return 2;
  }
  if (!a.manifest.empty()) {
    CaptureList list = read_manifest(a.manifest);
    if (!list.error.empty()) {
      std::fprintf(stderr, "uavtrack eval: --manifest %s\n", list.error.c_str());
      return 2;
    }
    q.captures = std::move(list.captures);
  } else if (!a.suite.empty()) {
    CaptureList list = find_suite(a.suite);
    if (!list.error.empty()) {
      std::fprintf(stderr, "uavtrack eval: --suite %s\n", list.error.c_str());
      return 2;
    }
    q.captures = std::move(list.captures);
  } else {
    std::string truth = a.truth;
    if (truth.empty() && a.truth_topic.empty() && a.capture.size() > 5 &&
        a.capture.compare(a.capture.size() - 5, 5, ".pcap") == 0)
      truth = a.capture.substr(0, a.capture.size() - 5) + ".gt.tum";
    if (truth.empty() == a.truth_topic.empty()) {
      std::fprintf(stderr,
                   "uavtrack eval: --capture needs --truth FILE.tum or --truth-topic TOPIC\n");
      return 2;
    }
    const std::filesystem::path capture(a.capture);
    const std::string name = capture.stem().string();
    // The simulator's facts beside it give the known start, as in a suite.
    const std::filesystem::path info = capture.parent_path() / (name + ".info.json");
    EvalCapture c{name, a.capture, truth,
                  std::filesystem::exists(info) ? info.string() : std::string{}};
    c.topic = a.topic;
    c.truth_topic = a.truth_topic;
    if (!a.truth_transform.empty()) {
      std::string error;
      c.truth_transform = core::parse_rigid_transform(a.truth_transform, error);
      if (!c.truth_transform) {
        std::fprintf(stderr, "uavtrack eval: --truth-transform: %s\n", error.c_str());
        return 2;
      }
    }
    if (a.time_offset_s) c.time_offset_ns = static_cast<core::TimeNs>(*a.time_offset_s * 1e9);
    if (!a.init.empty()) {
      c.init = replay::parse_xyz(a.init);
      if (!c.init) {
        std::fprintf(stderr, "uavtrack eval: --init %s: expected X,Y,Z in metres\n",
                     a.init.c_str());
        return 2;
      }
    }
    q.captures.push_back(std::move(c));
  }
  const MethodList methods = parse_method_list(a.methods);
  if (!methods.error.empty()) {
    std::fprintf(stderr, "uavtrack eval: --methods: %s\n", methods.error.c_str());
    return 2;
  }
  q.methods = methods.names;
  config::DaemonConfig file_config;
  if (a.config.given()) {
    const auto loaded = apply_config_file(a.config, "uavtrack eval", q);
    if (!loaded) return 2;
    file_config = *loaded;
  }
  // Runs whose start the truth cannot give (world truth without a transform) start by detection.
  q.base.detection = config::detection_config(file_config);
  if (!q.base.detection.detector_error.empty()) {
    std::fprintf(stderr, "uavtrack eval: %s\n", q.base.detection.detector_error.c_str());
    return 2;
  }
  q.jobs = a.jobs;
  q.start_by_detection = a.start == "detect";
  q.states_dir = a.states;
  if (!a.states.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.states, ec);
    if (ec) {
      std::fprintf(stderr, "uavtrack eval: --states %s: %s\n", a.states.c_str(),
                   ec.message().c_str());
      return 2;
    }
  }
  q.progress = !a.quiet;
  if (!a.plots.empty())
    for (const auto& m : plotted_methods(q.methods)) q.keep_estimates.insert(m);

  const EvalRun run = run_eval(q);
  for (const auto& e : run.skipped) std::fprintf(stderr, "uavtrack eval: skipped %s\n", e.c_str());
  for (const auto& e : run.errors) std::fprintf(stderr, "uavtrack eval: %s\n", e.c_str());
  if (run.results.tracks.empty()) {
    std::fprintf(stderr, "uavtrack eval: no capture could be evaluated\n");
    return 2;
  }
  const std::string tables = format_tables(run.results) + format_alignment(run.results);
  if (!a.json.to_stdout()) std::fputs(tables.c_str(), stdout);
  bool ok = run.errors.empty();
  if (!a.markdown.empty()) ok = write_file(a.markdown, tables) && ok;
  std::string json_error;
  if (!config::write_json(a.json, to_json(run.results), json_error)) {
    std::fprintf(stderr, "uavtrack eval: %s\n", json_error.c_str());
    ok = false;
  }
  if (!a.findings.empty())
    ok = write_file(a.findings, format_findings(check_findings(run.results))) && ok;
  if (!a.plots.empty()) {
    const PlotOutcome p = write_plots(run.results, a.plots);
    if (!p.error.empty()) {
      std::fprintf(stderr, "uavtrack eval: --plots: %s\n", p.error.c_str());
      ok = false;
    }
  }
  std::fprintf(a.json.to_stdout() ? stderr : stdout,
               "eval: %zu tracks x %zu methods = %zu replays in %.1f s with %u jobs\n",
               run.results.tracks.size(), q.methods.size(), run.replays, run.wall_seconds,
               run.jobs);
  return ok ? 0 : 1;
}
}  // namespace

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* c = app.add_subcommand(
      "eval", "Run the tracking methods over captures with ground truth: RMSE tables, JSON, plots");
  c->add_option("--suite", args->suite,
                "Folder of NAME.pcap with NAME.gt.tum (as uavtrack sim --suite writes it)");
  c->add_option("--capture", args->capture,
                "One recording: pcap/pcapng, ROS 1 bag or Livox Viewer .lvx");
  c->add_option("--manifest", args->manifest,
                "A YAML list of recordings of any kind with their truth (see README.md)");
  c->add_option("--truth", args->truth, "Its ground truth (TUM; default: X.gt.tum beside X.pcap)");
  c->add_option("--topic", args->topic, "The bag's LiDAR topic (default: its only one)");
  c->add_option("--truth-topic", args->truth_topic,
                "Ground truth from this topic of the bag (e.g. /vrpn_client_node/NAME/pose; a "
                "world frame)");
  c->add_option("--truth-transform", args->truth_transform,
                "World to sensor: x,y,z,qx,qy,qz,qw or a row-major 4x4 (default: fitted by least "
                "squares over each run)");
  c->add_option("--time-offset", args->time_offset_s,
                "Sensor clock minus truth clock, s (default: estimated)");
  c->add_option("--init", args->init,
                "Start of the track X,Y,Z (sensor frame) when the truth cannot give it");
  c->add_option("--methods", args->methods, "'all' or a comma-separated list of methods")
      ->capture_default_str();
  c->add_option("--start", args->start,
                "truth: every run starts from the truth where the UAV is first visible (the "
                "paper's known start); detect: by detection, with no start position")
      ->check(CLI::IsMember({"truth", "detect"}))
      ->capture_default_str();
  c->add_option("--jobs", args->jobs, "Replays run at once (default: one per core)");
  config::add_json_option(*c, args->json, "Every number");
  c->add_option("--markdown", args->markdown, "Write the tables (Markdown)");
  c->add_option("--findings", args->findings,
                "Write the paper's findings, checked against the numbers (Markdown)");
  c->add_option("--plots", args->plots, "Write PNG plots per track to this folder (gnuplot)");
  c->add_option("--states", args->states,
                "Write every run's states to this folder as TRACK.METHOD.csv (as replay --csv)");
  config::add_command_config_options(*c, args->config,
                                     "the tracker parameters every method starts from");
  c->add_flag("--quiet", args->quiet, "No progress on stderr");
  c->callback([args] {
    const int code = run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::eval
