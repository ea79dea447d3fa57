#pragma once
// `uavtrack-bench bag`: the same synthetic capture replayed as pcap and as a bag of
// livox_ros_driver/CustomMsg (the points as the ROS driver converts them, float32): replay speed
// of each, the largest difference between their states, and the bag replay's peak memory (a child
// process, so that nothing of the benchmark itself is counted).

#include <cstdint>
#include <string>

namespace uavtrack::bench {

struct BagReplayBenchOptions {
  double seconds = 60.0;
  double message_hz = 100.0;  // CustomMsg messages per second (livox_ros_driver's publish_freq)
  std::string compression = "none";
};

struct BagReplayBenchResult {
  std::string error;
  double capture_seconds = 0.0;
  double pcap_mb = 0.0, bag_mb = 0.0;
  std::uint64_t messages = 0, points = 0;
  double pcap_realtime = 0.0, bag_realtime = 0.0;
  std::uint64_t states_pcap = 0, states_bag = 0, states_compared = 0;
  double max_state_difference_m = 0.0;
  double bag_peak_rss_mb = 0.0;  // of `uavtrack replay FILE.bag` as a process of its own
};

BagReplayBenchResult run_bag_replay_bench(const BagReplayBenchOptions& options);
std::string to_json(const BagReplayBenchResult& r);

}  // namespace uavtrack::bench
