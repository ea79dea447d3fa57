// uavtrack: one program, one subcommand per job.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "driver_commands.hpp"
#include "replay_command.hpp"
#include "sim_command.hpp"
#include "tracker_bench.hpp"

int main(int argc, char** argv) {
  CLI::App app{"uavtrack: track a UAV with a Livox Horizon and broadcast its state over LCM"};
  app.require_subcommand(1);

  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print figures");
  bench->require_subcommand(1);
  CLI::App* tracker = bench->add_subcommand(
      "tracker", "Per-scan cost of the dual tracker with full windows vs the KD-tree reference");
  uavtrack::bench::TrackerBenchOptions opts;
  bool json = false;
  tracker->add_option("--scans", opts.scans, "Scans measured")->check(CLI::Range(10, 100000));
  tracker->add_option("--reference-scans", opts.reference_scans, "Scans of the reference")
      ->check(CLI::Range(5, 10000));
  tracker->add_option("--seed", opts.seed, "Seed of the synthetic stream");
  tracker->add_flag("--json", json, "One JSON object on stdout");

  uavtrack::replay::add_replay_command(app);
  uavtrack::capture::add_sim_command(app);

  uavtrack::daemon::DiscoverArgs discover_args;
  CLI::App* discover = uavtrack::daemon::add_discover_command(app, discover_args);
  uavtrack::daemon::EmulateArgs emulate_args;
  CLI::App* emulate = uavtrack::daemon::add_emulate_command(app, emulate_args);

  CLI11_PARSE(app, argc, argv);

  if (*discover) return uavtrack::daemon::run_discover(discover_args);
  if (*emulate) return uavtrack::daemon::run_emulate(emulate_args);
  if (*tracker) {
    const auto r = uavtrack::bench::run_tracker_bench(opts);
    if (json) {
      std::printf("%s\n", uavtrack::bench::to_json(r).c_str());
    } else {
      std::printf("dual tracker, full windows (AST %d, ADT %d scans of %d points)\n", r.ast_window,
                  r.adt_window, r.points_per_scan);
      std::printf("  median %.1f us, p99 %.1f us per scan, %.3f allocations per scan\n",
                  r.dual_us_median, r.dual_us_p99, r.allocs_per_scan);
      std::printf("reference (KD-tree over the window every scan): median %.1f us\n",
                  r.reference_us_median);
      std::printf("speedup %.1fx\n", r.speedup);
    }
  }
  return 0;
}
