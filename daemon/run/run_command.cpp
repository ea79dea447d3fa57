#include "run_command.hpp"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>

#include "config_cli.hpp"
#include "daemon_signals.hpp"
#include "detection_config.hpp"
#include "lcm_command_listener.hpp"
#include "lcm_publishers.hpp"
#include "lcm_url.hpp"
#include "live_ingest.hpp"
#include "live_pipeline_config.hpp"
#include "log_throttle.hpp"
#include "status_loop.hpp"
#include "systemd_notify.hpp"
#include "track_commands.hpp"
#include "tracker_heartbeat.hpp"

namespace uavtrack::run {

namespace {

driver::DeviceSessionConfig session_config(const config::DeviceSettings& d) {
  driver::DeviceSessionConfig c;
  c.session.broadcast_code = d.broadcast_code;
  if (!d.device_ip.empty()) c.session.device_ip = driver::parse_ipv4(d.device_ip);
  if (!d.host_ip.empty()) c.session.host_ip = driver::parse_ipv4(d.host_ip);
  c.session.imu = d.imu;
  c.session.heartbeat_timeout = driver::Millis(static_cast<long long>(d.heartbeat_timeout_s * 1e3));
  c.session.data_timeout = driver::Millis(static_cast<long long>(d.data_timeout_s * 1e3));
  c.broadcast_bind = d.broadcast_bind;
  c.broadcast_port = d.broadcast_port;
  c.host_bind = d.host_bind;
  c.cmd_port = d.cmd_port;
  c.data_port = d.data_port;
  c.receive_buffer_bytes = d.receive_buffer_bytes;
  return c;
}

// The device session's sockets into the pipeline, or nullptr after logging why not.
std::unique_ptr<live::LiveIngest> make_ingest(const config::DaemonConfig& cfg,
                                              pipeline::TrackingPipeline& pipe,
                                              config::LogThrottle& status_word_log) {
  try {
    return std::make_unique<live::LiveIngest>(
        session_config(cfg.device), &pipe, nullptr,
        [&status_word_log](const driver::SessionEvent& e) {
          using K = driver::SessionEvent::Kind;
          if (e.kind == K::status_changed) {
            // Each data packet carries the status word: a damaged one must not flood the log.
            std::uint64_t left_out = 0;
            if (status_word_log.allow(pipeline::monotonic_ns(), left_out))
              spdlog::info("device: {}", e.text);
          } else if (e.kind == K::lost || e.kind == K::foreign_broadcast) {
            spdlog::warn("device: {}", e.text);
          } else {
            spdlog::info("device: {}", e.text);
          }
        });
  } catch (const std::exception& e) {
    spdlog::critical("device sockets: {}", e.what());
    return nullptr;
  }
}

int run(const config::ConfigArgs& args) {
  if (args.check_only) return config::check_config(args.path, config::overrides_of(args));
  const config::LoadResult loaded = config::load_config(args);
  if (!loaded.ok()) {
    std::fprintf(stderr, "uavtrack run: %s\n", loaded.describe().c_str());
    return 1;
  }
  const config::DaemonConfig& cfg = loaded.config;
  if (args.print) {
    std::fputs(config::to_yaml(cfg).c_str(), stdout);
    return 0;
  }
  config::setup_logging(cfg.log_level);

  // Taken by this thread alone (sigtimedwait); main() blocked them before any thread started.
  const sigset_t signals = daemon_signals();
  block_daemon_signals();

  const auto url = config::parse_lcm_url(cfg.lcm.url);  // checked by load_config already
  lcm::LCM lcm(cfg.lcm.url);
  if (!url.url || !lcm.good()) {
    spdlog::critical("LCM: cannot open {} (for udpm, the host needs a multicast route)",
                     cfg.lcm.url);
    return 1;
  }
  service::SystemdNotifier notifier;
  if (!notifier.error().empty())
    spdlog::error("systemd listens, but is not told that the daemon is up: {}", notifier.error());
  TrackerHeartbeat heartbeat(notifier);
  lcm_io::LcmStatePublisher state_publisher(lcm, cfg.lcm.state_channel);
  lcm_io::LcmStatusPublisher status_publisher(lcm, cfg.lcm.status_channel);

  pipeline::PipelineConfig pc = config::live_pipeline_config(cfg);
  pc.detection = config::detection_config(cfg);  // init_mode detect; init-mode commands switch it
  if (!pc.detection.detector_error.empty()) {
    std::fprintf(stderr, "uavtrack run: %s\n", pc.detection.detector_error.c_str());
    return 1;
  }
  pipeline::TrackingPipeline pipe(pc, {&state_publisher, &heartbeat});

  TrackCommands commands(cfg, pipe);
  commands.start_from_config();
  heartbeat.restart = [&commands] { return commands.restart_at_position(); };
  std::unique_ptr<lcm::LCM> command_lcm;  // its own instance: handled by the listener's thread only
  if (cfg.lcm.accept_commands) command_lcm = std::make_unique<lcm::LCM>(cfg.lcm.url);
  const std::unique_ptr<lcm_io::LcmCommandListener> listener =
      command_lcm ? commands.make_listener(*command_lcm) : nullptr;

  config::LogThrottle status_word_log;
  const std::unique_ptr<live::LiveIngest> ingest = make_ingest(cfg, pipe, status_word_log);
  if (!ingest) return 1;
  pipe.start();
  if (listener) listener->start();
  ingest->start();
  notifier.ready_with_status(describe_device(ingest->snapshot()));
  spdlog::info("up: data port {}, LCM {} (state {}, status {}, commands {})", ingest->data_port(),
               cfg.lcm.url, cfg.lcm.state_channel, cfg.lcm.status_channel,
               listener ? cfg.lcm.command_channel : "switched off by lcm.accept_commands");

  run_status_loop({cfg, *ingest, pipe, heartbeat, commands, listener.get(), url.url->port}, signals,
                  status_publisher, notifier);
  notifier.stopping();
  ingest->stop();
  if (listener) listener->stop();
  pipe.stop();
  spdlog::info("stopped: {} states published", state_publisher.published());
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<config::ConfigArgs>();
  CLI::App* c = app.add_subcommand(
      "run", "The daemon: track the UAV with the LiDAR and broadcast its state over LCM");
  config::add_config_options(*c, *args);
  c->callback([args] {
    const int code = run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::run
