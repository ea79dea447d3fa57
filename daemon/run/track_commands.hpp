#pragma once
// What starts, resets and switches the daemon's track: the configuration's start position (again
// after each loss in init_mode position) and the LCM commands, into the pipeline's command queue.

#include <atomic>
#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <mutex>

#include "daemon_config.hpp"
#include "lcm_command_listener.hpp"
#include "log_throttle.hpp"
#include "tracking_pipeline.hpp"

namespace uavtrack::run {

class TrackCommands {
 public:
  TrackCommands(const config::DaemonConfig& cfg, pipeline::TrackingPipeline& pipe);

  // Starts the track at track.start_position when the configuration asks for it.
  void start_from_config();
  // In init_mode position without a track: starts it again (on the tracker thread); false when
  // the mode is another or no position is configured.
  bool restart_at_position();
  // The listener of lcm.command_channel on its own LCM instance, not started; nullptr when
  // lcm.accept_commands is false.
  std::unique_ptr<lcm_io::LcmCommandListener> make_listener(lcm::LCM& command_lcm);

  config::InitMode init_mode() const;
  // Commands the pipeline's queue had no room for.
  std::uint64_t queue_full() const { return queue_full_.load(std::memory_order_relaxed); }

 private:
  void obey(const lcm_io::Command& c);
  void refused(const std::string& reason);

  const config::DaemonConfig& cfg_;
  pipeline::TrackingPipeline& pipe_;
  mutable std::mutex mode_mutex_;
  config::InitMode init_mode_;
  // The pipeline's command queue takes one producer at a time: the listener's thread and the
  // tracker thread (restarts in init_mode position) both go through this mutex.
  std::mutex command_mutex_;
  std::atomic<std::uint64_t> queue_full_{0};
  // Anyone who reaches the multicast group can send commands: refusals are logged at most once a
  // second and valid commands at most ten lines a second, with the number left out.
  config::LogThrottle refusal_log_;
  config::LogThrottle command_log_{100'000'000};
};

}  // namespace uavtrack::run
