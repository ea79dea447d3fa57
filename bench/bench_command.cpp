#include "bench_command.hpp"

#include <cstdio>
#include <memory>

#include "bag_replay_bench.hpp"
#include "detect_bench.hpp"
#include "json_report.hpp"
#include "pipeline_bench.hpp"
#include "replay_bench.hpp"
#include "tracker_bench.hpp"
#include "uavtrack/driver/bench/decode_bench.hpp"

namespace uavtrack::bench {

namespace {
void add_tracker(CLI::App& bench) {
  struct Args {
    TrackerBenchOptions options;
    config::JsonOutput json;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = bench.add_subcommand(
      "tracker", "Per-scan cost of the dual tracker with full windows vs the KD-tree reference");
  c->add_option("--scans", a->options.scans, "Scans measured")->check(CLI::Range(10, 100000));
  c->add_option("--reference-scans", a->options.reference_scans, "Scans of the reference")
      ->check(CLI::Range(5, 10000));
  c->add_option("--seed", a->options.seed, "Seed of the synthetic stream");
  config::add_json_option(*c, a->json, "The figures");
  c->callback([a] {
    const TrackerBenchResult r = run_tracker_bench(a->options);
    if (!report_json("tracker", a->json, to_json(r))) return;
    std::printf("dual tracker, full windows (AST %d, ADT %d scans of %d points)\n", r.ast_window,
                r.adt_window, r.points_per_scan);
    std::printf("  median %.1f us, p99 %.1f us per scan, %.3f allocations per scan\n",
                r.dual_us_median, r.dual_us_p99, r.allocs_per_scan);
    std::printf("reference (KD-tree over the window every scan): median %.1f us\n",
                r.reference_us_median);
    std::printf("speedup %.1fx\n", r.speedup);
  });
}

void add_replay(CLI::App& bench) {
  struct Args {
    ReplayBenchOptions options;
    config::JsonOutput json;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = bench.add_subcommand(
      "replay", "Replay speed (capture seconds per wall second) and peak memory at --speed max");
  c->add_option("--seconds", a->options.seconds, "Length of the synthetic capture")
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  c->add_option("--capture", a->options.capture, "Replay this capture instead");
  c->add_option("--init", a->options.init,
                "Start of the track (X,Y,Z); default: the synthetic capture's, none for --capture "
                "(the detector searches)");
  config::add_json_option(*c, a->json, "The figures");
  c->callback([a] {
    const ReplayBenchResult r = run_replay_bench(a->options);
    if (!r.error.empty()) {
      std::fprintf(stderr, "uavtrack-bench replay: %s\n", r.error.c_str());
      throw CLI::RuntimeError(2);
    }
    if (!report_json("replay", a->json, to_json(r))) return;
    std::printf("replayed %.1f s of capture (%.0f MB, %llu packets) in %.3f s: %.0fx real time\n",
                r.capture_seconds, r.capture_mb, static_cast<unsigned long long>(r.packets),
                r.wall_seconds, r.realtime_factor);
    std::printf("peak RSS %.1f MB\n", r.peak_rss_mb);
  });
}

void add_bag(CLI::App& bench) {
  struct Args {
    BagReplayBenchOptions options;
    config::JsonOutput json;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = bench.add_subcommand(
      "bag",
      "The same capture replayed as pcap and as a bag of CustomMsg: speed, state "
      "difference, the bag replay's peak memory");
  c->add_option("--seconds", a->options.seconds, "Length of the synthetic capture")
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  c->add_option("--message-hz", a->options.message_hz, "CustomMsg messages per second")
      ->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  c->add_option("--compression", a->options.compression, "Chunks: none, bz2 or lz4")
      ->capture_default_str();
  config::add_json_option(*c, a->json, "The figures");
  c->callback([a] {
    const BagReplayBenchResult r = run_bag_replay_bench(a->options);
    if (!r.error.empty()) {
      std::fprintf(stderr, "uavtrack-bench bag: %s\n", r.error.c_str());
      throw CLI::RuntimeError(2);
    }
    if (!report_json("bag", a->json, to_json(r))) return;
    std::printf("%.1f s of capture: pcap %.0f MB, bag %.0f MB (%llu CustomMsg, %llu points)\n",
                r.capture_seconds, r.pcap_mb, r.bag_mb, static_cast<unsigned long long>(r.messages),
                static_cast<unsigned long long>(r.points));
    std::printf("replay: pcap %.0fx real time, bag %.0fx real time (target >= 200x)\n",
                r.pcap_realtime, r.bag_realtime);
    std::printf(
        "states: %llu from the pcap, %llu from the bag, %llu compared, largest "
        "difference %.3f mm (target <= 1 mm)\n",
        static_cast<unsigned long long>(r.states_pcap),
        static_cast<unsigned long long>(r.states_bag),
        static_cast<unsigned long long>(r.states_compared), 1000.0 * r.max_state_difference_m);
    std::printf("bag replay peak RSS %.1f MB (target <= 64 MB)\n", r.bag_peak_rss_mb);
  });
}

void add_decode(CLI::App& bench) {
  struct Args {
    std::size_t packets = 2'000'000;
    config::JsonOutput json;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c =
      bench.add_subcommand("decode", "Decoding Horizon data packets (type 2) into points");
  c->add_option("--packets", a->packets, "Packets decoded")->capture_default_str();
  config::add_json_option(*c, a->json, "The figures");
  c->callback([a] {
    const driver::bench::DecodeBenchResult r = driver::bench::bench_decode(a->packets);
    char json[160];
    std::snprintf(json, sizeof json,
                  "{\"packets\": %zu, \"ns_per_packet\": %.1f, \"packets_per_second\": %.0f}",
                  r.packets, r.ns_per_packet, r.packets_per_second);
    if (!report_json("decode", a->json, json)) return;
    std::printf("%zu packets in %.3f s: %.1f ns per packet, %.2f M packets/s (%zu points)\n",
                r.packets, r.seconds, r.ns_per_packet, r.packets_per_second / 1e6, r.points);
  });
}
void add_pipeline(CLI::App& bench) {
  struct Args {
    PipelineBenchOptions options;
    config::JsonOutput json;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = bench.add_subcommand(
      "pipeline", "The live path from an emulated Horizon to LCM: latency, CPU, RSS, soak drops");
  c->add_option("--seconds", a->options.seconds, "Measured at the nominal rate")
      ->check(CLI::Range(0.5, 3600.0))
      ->capture_default_str();
  c->add_option("--soak-seconds", a->options.soak_seconds, "Soak at --soak-rate x the rate")
      ->check(CLI::Range(0.5, 3600.0))
      ->capture_default_str();
  c->add_option("--soak-rate", a->options.soak_rate_scale, "Packet rate of the soak, x nominal")
      ->check(CLI::Range(1.0, 100.0))
      ->capture_default_str();
  c->add_flag("--searching", a->options.searching,
              "No track: the detector searches all the time (every track it starts is dropped)");
  c->add_option("--handoff-scans", a->options.handoff_scans,
                "With --searching: detect.handoff_scans (0: detection on the tracker thread)")
      ->check(CLI::Range(0, 999));
  config::add_json_option(*c, a->json, "The figures");
  c->callback([a] {
    const PipelineBenchResult r = run_pipeline_bench(a->options);
    if (!r.error.empty()) {
      std::fprintf(stderr, "uavtrack-bench pipeline: %s\n", r.error.c_str());
      throw CLI::RuntimeError(2);
    }
    if (report_json("pipeline", a->json, to_json(r))) std::fputs(to_text(r).c_str(), stdout);
  });
}
}  // namespace

void add_bench_commands(CLI::App& app) {
  add_tracker(app);
  add_replay(app);
  add_bag(app);
  add_decode(app);
  add_pipeline(app);
  detect_cli::add_detect_bench(app);
}

}  // namespace uavtrack::bench
