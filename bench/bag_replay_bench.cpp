#include "bag_replay_bench.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "custom_msg_bag.hpp"
#include "replay.hpp"
#include "replay_bench.hpp"

extern char** environ;

namespace uavtrack::bench {

namespace {

// Positions by sensor time, as a sink.
class StateTable final : public pipeline::StateSink {
 public:
  void on_state(const pipeline::PublishedState& s) override {
    if (s.state.has_estimate) positions[s.state.t_ns] = s.state.position;
  }
  std::map<core::TimeNs, Eigen::Vector3d> positions;
};

// Peak RSS of `uavtrack replay BAG --init ... --quiet` run as a child (ru_maxrss of wait4), MB:
// the `uavtrack` beside this program (they are built and installed in one folder).
double child_replay_rss_mb(const std::string& bag, const std::string& init, std::string& error) {
  const std::string self =
      (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "uavtrack").string();
  std::vector<std::string> args{self, "replay", bag, "--init", init, "--quiet"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = "cannot start " + self;
    return 0.0;
  }
  int status = 0;
  rusage u{};
  wait4(pid, &status, 0, &u);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) error = "the child replay failed";
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

}  // namespace

BagReplayBenchResult run_bag_replay_bench(const BagReplayBenchOptions& o) {
  BagReplayBenchResult r;
  const auto base =
      std::filesystem::temp_directory_path() / ("uavtrack-bench-bag-" + std::to_string(::getpid()));
  const std::string pcap = base.string() + ".pcap", bag = base.string() + ".bag";
  const auto cleanup = [&] {
    std::error_code ec;
    for (const auto& f : {pcap, pcap + ".gt.tum", bag}) std::filesystem::remove(f, ec);
  };
  r.error = write_bench_capture(pcap, o.seconds);
  const recording::ChunkCompression comp = recording::chunk_compression(o.compression);
  if (r.error.empty() && comp == recording::ChunkCompression::unknown)
    r.error = "--compression " + o.compression + ": expected none, bz2 or lz4";
  if (r.error.empty()) {
    const auto w =
        write_custom_msg_bag(pcap, bag, static_cast<std::int64_t>(1e9 / o.message_hz), comp);
    r.error = w.error;
    r.messages = w.messages;
    r.points = w.points;
  }
  if (!r.error.empty()) {
    cleanup();
    return r;
  }
  std::error_code ec;
  r.pcap_mb = static_cast<double>(std::filesystem::file_size(pcap, ec)) / 1e6;
  r.bag_mb = static_cast<double>(std::filesystem::file_size(bag, ec)) / 1e6;
  const std::string init = "14,0,1.5";
  StateTable from_pcap, from_bag;
  for (auto* run : {&from_pcap, &from_bag}) {
    replay::ReplayRequest q;
    q.capture = run == &from_pcap ? pcap : bag;
    q.init = replay::parse_xyz(init);
    q.progress = false;
    q.sinks.push_back(run);
    const replay::ReplayResult res = replay::run_replay(q);
    if (res.exit_code != 0) {
      r.error = res.error;
      cleanup();
      return r;
    }
    const double factor = res.wall_seconds > 0 ? res.capture_seconds / res.wall_seconds : 0.0;
    (run == &from_pcap ? r.pcap_realtime : r.bag_realtime) = factor;
    if (run == &from_pcap) r.capture_seconds = res.capture_seconds;
  }
  r.states_pcap = from_pcap.positions.size();
  r.states_bag = from_bag.positions.size();
  for (const auto& [t, p] : from_pcap.positions) {
    const auto it = from_bag.positions.find(t);
    if (it == from_bag.positions.end()) continue;
    ++r.states_compared;
    r.max_state_difference_m = std::max(r.max_state_difference_m, (it->second - p).norm());
  }
  std::string child_error;
  r.bag_peak_rss_mb = child_replay_rss_mb(bag, init, child_error);
  if (!child_error.empty()) r.error = child_error;
  cleanup();
  return r;
}

std::string to_json(const BagReplayBenchResult& r) {
  char b[600];
  std::snprintf(b, sizeof b,
                "{\"capture_seconds\": %.2f, \"pcap_mb\": %.1f, \"bag_mb\": %.1f, \"messages\": "
                "%llu, \"points\": %llu, \"pcap_realtime_factor\": %.1f, "
                "\"bag_realtime_factor\": %.1f, \"states_pcap\": %llu, \"states_bag\": %llu, "
                "\"states_compared\": %llu, \"max_state_difference_m\": %.6f, "
                "\"bag_peak_rss_mb\": %.1f}",
                r.capture_seconds, r.pcap_mb, r.bag_mb, static_cast<unsigned long long>(r.messages),
                static_cast<unsigned long long>(r.points), r.pcap_realtime, r.bag_realtime,
                static_cast<unsigned long long>(r.states_pcap),
                static_cast<unsigned long long>(r.states_bag),
                static_cast<unsigned long long>(r.states_compared), r.max_state_difference_m,
                r.bag_peak_rss_mb);
  return b;
}

}  // namespace uavtrack::bench
