#pragma once
// The daemon's main thread once everything runs: the status report every lcm.status_period_s,
// systemd's status line and (without data) its watchdog, and the signals, until SIGINT or SIGTERM.

#include <signal.h>

#include <cstdint>

#include "daemon_config.hpp"
#include "lcm_command_listener.hpp"
#include "lcm_publishers.hpp"
#include "live_ingest.hpp"
#include "systemd_notify.hpp"
#include "track_commands.hpp"
#include "tracker_heartbeat.hpp"
#include "tracking_pipeline.hpp"

namespace uavtrack::run {

struct DaemonParts {
  const config::DaemonConfig& cfg;
  live::LiveIngest& ingest;
  pipeline::TrackingPipeline& pipe;
  const TrackerHeartbeat& heartbeat;
  const TrackCommands& commands;
  const lcm_io::LcmCommandListener* listener;  // nullptr: commands switched off
  // The UDP port LCM receives commands on (0: none): its receive-buffer overflows are commands
  // dropped.
  std::uint16_t command_port = 0;
};

// Returns when one of `signals` (blocked in this thread) is SIGINT or SIGTERM.
void run_status_loop(const DaemonParts& d, const sigset_t& signals,
                     lcm_io::LcmStatusPublisher& publisher, service::SystemdNotifier& notifier);

// systemd's status line for the device session's state.
std::string describe_device(const driver::SessionSnapshot& s);

}  // namespace uavtrack::run
