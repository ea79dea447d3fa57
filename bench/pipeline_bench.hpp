#pragma once
// `uavtrack-bench pipeline`: the daemon's live path end to end. An emulated Horizon (a forked
// child process, so that its CPU is not counted) streams a moving target over loopback UDP into
// DeviceSession + LiveIngest + TrackingPipeline + the LCM state publisher, as `uavtrack run`
// wires them. Measured: latency from the datagram that completed a scan to its LCM state, CPU and
// peak RSS of the daemon side at the nominal rate; drops in a soak at a multiple of the rate.

#include <cstdint>
#include <string>

namespace uavtrack::bench {

struct PipelineBenchOptions {
  double seconds = 10.0;       // measured at the nominal rate (after 1 s of warm-up)
  double soak_seconds = 60.0;  // at soak_rate_scale times the nominal packet rate
  double soak_rate_scale = 10.0;
  std::string lcm_url = "memq://";  // in-process: the benchmark touches no network
  // Searching: no track is started; the detector runs (init_mode detect) and any track it starts
  // is dropped again, so that every state is measured while the detector searches.
  bool searching = false;
  int handoff_scans = -1;  // detect.handoff_scans; -1: the configuration's default
};

struct PipelinePhaseResult {
  double seconds = 0.0;
  double rate_scale = 1.0;
  std::uint64_t packets = 0;  // point packets decoded in the measured window
  double packets_per_s = 0.0;
  std::uint64_t states = 0;           // states received over LCM in the window
  std::uint64_t tracking_states = 0;  // of them, with status tracking
  double latency_p50_ms = 0.0;
  double latency_p99_ms = 0.0;
  double latency_max_ms = 0.0;
  double cpu_percent = 0.0;  // of one core, daemon side
  std::uint64_t ring_drops = 0;
  std::int64_t socket_drops = -1;  // the data socket's drops in /proc/net/udp; -1 unknown
  std::uint64_t decoder_rejects = 0;
  std::uint64_t lost_packets = 0;      // estimated from gaps in the sensor's timestamps
  std::uint64_t emulator_skipped = 0;  // packets the emulator could not send in time
  std::uint64_t queue_high_water = 0;  // blocks
  std::uint64_t detection_runs = 0;
  double untracked_latency_p99_ms = 0.0;  // states with no track (waiting or lost)
  double untracked_latency_max_ms = 0.0;
};

struct PipelineBenchResult {
  std::string error;
  std::string lcm_url;
  bool searching = false;
  int handoff_scans = 0;
  PipelinePhaseResult nominal;
  PipelinePhaseResult soak;
  double rss_mb_before = 0.0;        // this process before the pipeline was built
  double peak_rss_mb_nominal = 0.0;  // daemon side (this process), after the nominal phase
  double peak_rss_mb = 0.0;          // ... after the soak
};

// How CPU is attributed, printed with the figures.
inline constexpr const char* kPipelineCpuMethod =
    "CPU clock of this process minus the benchmark's LCM subscriber thread; the emulator runs in "
    "a forked child process";

PipelineBenchResult run_pipeline_bench(const PipelineBenchOptions& options);
std::string to_json(const PipelineBenchResult& r);
// The human-readable report, with the targets beside the figures.
std::string to_text(const PipelineBenchResult& r);

}  // namespace uavtrack::bench
