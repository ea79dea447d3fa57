#include "run_command.hpp"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <mutex>

#include "config_cli.hpp"
#include "daemon_signals.hpp"
#include "detection_config.hpp"
#include "lcm_command_listener.hpp"
#include "lcm_publishers.hpp"
#include "lcm_url.hpp"
#include "live_ingest.hpp"
#include "log_throttle.hpp"
#include "systemd_notify.hpp"
#include "udp_sockets.hpp"

namespace uavtrack::run {

namespace {

// The tracker thread's heartbeat for systemd's watchdog, and the latest track status. Without a
// track (lost, or waiting after a reset) it asks `restart` once to start one again (init_mode
// position); restart returns whether it did.
class TrackerHeartbeat final : public pipeline::StateSink {
 public:
  explicit TrackerHeartbeat(service::SystemdNotifier& n) : notifier_(n) {}
  void on_state(const pipeline::PublishedState& s) override {
    notifier_.watchdog_if_due(std::chrono::steady_clock::now());
    status_.store(s.state.status, std::memory_order_relaxed);
    const bool no_track =
        s.state.status == core::TrackStatus::lost || s.state.status == core::TrackStatus::waiting;
    if (!no_track) {
      restart_asked_ = false;
    } else if (!restart_asked_ && restart) {
      restart_asked_ = restart();
    }
  }
  core::TrackStatus status() const { return status_.load(std::memory_order_relaxed); }

  std::function<bool()> restart;  // set before the pipeline starts; runs on the tracker thread

 private:
  service::SystemdNotifier& notifier_;
  std::atomic<core::TrackStatus> status_{core::TrackStatus::waiting};
  bool restart_asked_ = false;
};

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

std::string describe_device(const driver::SessionSnapshot& s) {
  switch (s.state) {
    case driver::SessionState::searching:
      return "waiting for the LiDAR (listening for its broadcast)";
    case driver::SessionState::connecting:
      return "connecting to the LiDAR";
    case driver::SessionState::streaming:
      return "tracking: LiDAR streaming";
    case driver::SessionState::lost:
      return "LiDAR lost: waiting for it to come back";
  }
  return "";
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
  TrackerHeartbeat heartbeat(notifier);
  lcm_io::LcmStatePublisher state_publisher(lcm, cfg.lcm.state_channel);
  lcm_io::LcmStatusPublisher status_publisher(lcm, cfg.lcm.status_channel);

  pipeline::PipelineConfig pc;
  pc.tracker = config::tracker_config(cfg);
  pc.scan = cfg.scan;
  pc.ring_blocks = cfg.ring_blocks;
  pc.wait_when_full = false;  // live: a full ring drops and counts, never blocks the socket
  pc.detection = config::detection_config(cfg);  // init_mode detect; init-mode commands switch it
  if (!pc.detection.detector_error.empty()) {
    std::fprintf(stderr, "uavtrack run: %s\n", pc.detection.detector_error.c_str());
    return 1;
  }
  pipeline::TrackingPipeline pipe(pc, {&state_publisher, &heartbeat});

  std::mutex mode_mutex;
  config::InitMode init_mode = cfg.track.init_mode;
  // The pipeline's command queue takes one producer at a time: the listener's thread and the
  // tracker thread (restarts in init_mode position) both go through this mutex.
  std::mutex command_mutex;
  std::atomic<std::uint64_t> commands_queue_full{0};
  if (cfg.track.init_mode == config::InitMode::position && cfg.track.start_position)
    pipe.command_start(*cfg.track.start_position, cfg.track.start_velocity,
                       pipeline::TrackOrigin::position);
  heartbeat.restart = [&] {
    {
      const std::lock_guard lock(mode_mutex);
      if (init_mode != config::InitMode::position || !cfg.track.start_position) return false;
    }
    spdlog::info("no track: starting again at track.start_position");
    const std::lock_guard lock(command_mutex);
    return pipe.command_start(*cfg.track.start_position, cfg.track.start_velocity,
                              pipeline::TrackOrigin::position);
  };

  lcm_io::CommandLimits limits;
  limits.max_abs_position_m = cfg.track.max_abs_position_m;
  limits.max_abs_velocity_mps = cfg.track.max_abs_velocity_mps;
  limits.detect_available = true;
  // Anyone who reaches the multicast group can send commands: refusals are logged at most once a
  // second, with the number left out.
  config::LogThrottle refusal_log;
  config::LogThrottle command_log(100'000'000);
  const auto queued = [&commands_queue_full](bool ok) {
    if (!ok) commands_queue_full.fetch_add(1, std::memory_order_relaxed);
  };
  std::unique_ptr<lcm::LCM> command_lcm;  // its own instance: handled by the listener's thread only
  std::unique_ptr<lcm_io::LcmCommandListener> listener;
  if (cfg.lcm.accept_commands) {
    command_lcm = std::make_unique<lcm::LCM>(cfg.lcm.url);
    listener = std::make_unique<lcm_io::LcmCommandListener>(
        *command_lcm, cfg.lcm.command_channel, limits,
        [&](const lcm_io::Command& c) {
          // Valid commands can flood too: at most ten lines a second, with the number left out.
          std::uint64_t left_out = 0;
          if (command_log.allow(pipeline::monotonic_ns(), left_out)) {
            if (left_out > 0) spdlog::info("{} more commands since the last line", left_out);
            spdlog::info("command: {}", lcm_io::describe(c));
          }
          switch (c.kind) {
            case lcm_io::Command::Kind::start: {
              const std::lock_guard lock(command_mutex);
              queued(pipe.command_start(c.position, c.velocity));
              break;
            }
            case lcm_io::Command::Kind::reset: {
              const std::lock_guard lock(command_mutex);
              queued(pipe.command_reset());
              break;
            }
            case lcm_io::Command::Kind::set_init_mode: {
              const std::lock_guard lock(mode_mutex);
              init_mode = c.init_mode;
              pipe.set_auto_init(c.init_mode == config::InitMode::detect);
              break;
            }
          }
        },
        [&refusal_log](const std::string& reason) {
          std::uint64_t left_out = 0;
          if (!refusal_log.allow(pipeline::monotonic_ns(), left_out)) return;
          if (left_out > 0) {
            spdlog::warn("command refused: {} ({} more refused since the last line)", reason,
                         left_out);
          } else {
            spdlog::warn("command refused: {}", reason);
          }
        });
  }

  config::LogThrottle status_word_log;
  std::unique_ptr<live::LiveIngest> ingest;
  try {
    ingest = std::make_unique<live::LiveIngest>(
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
    return 1;
  }
  pipe.start();
  if (listener) listener->start();
  ingest->start();
  notifier.ready_with_status(describe_device(ingest->snapshot()));
  spdlog::info("up: data port {}, LCM {} (state {}, status {}, commands {})", ingest->data_port(),
               cfg.lcm.url, cfg.lcm.state_channel, cfg.lcm.status_channel,
               listener ? cfg.lcm.command_channel : "switched off by lcm.accept_commands");

  const auto started = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(cfg.lcm.status_period_s));
  lcm_io::RateMeter meter;
  std::string last_status_text;
  // A signal wakes the wait early; the report stays due at its time (a SIGHUP must not skip one).
  for (auto next = started + period;;) {
    const auto wait =
        std::max(std::chrono::nanoseconds(0), std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                  next - std::chrono::steady_clock::now()));
    const timespec ts{static_cast<time_t>(wait.count() / 1'000'000'000),
                      static_cast<long>(wait.count() % 1'000'000'000)};
    const int sig = sigtimedwait(&signals, nullptr, &ts);
    if (sig == SIGINT || sig == SIGTERM) {
      spdlog::info("signal {}: stopping", sig == SIGINT ? "SIGINT" : "SIGTERM");
      break;
    }
    if (sig == SIGHUP) {
      spdlog::info("SIGHUP: the configuration is read at start; restart the service to reload it");
    } else if (sig > 0) {
      spdlog::info("signal {} ignored", sig == SIGUSR1 ? "SIGUSR1" : "SIGUSR2");
    }
    const auto now = std::chrono::steady_clock::now();
    if (now < next) continue;
    // Late by more than a period (a stalled host): the next report one period from now.
    next = now - next >= period ? now + period : next + period;

    // The status report.
    const driver::SessionSnapshot session = ingest->snapshot();
    const pipeline::PipelineCounters counters = pipe.counters();
    lcm_io::StatusSnapshot s;
    s.wall_time_us = live::realtime_ns() / 1000;
    s.uptime_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now - started).count();
    lcm_io::fill_from_pipeline(counters, cfg.ring_blocks, s);
    lcm_io::fill_from_session(session, s);
    const auto rates = meter.update(s.uptime_ns, counters.decoder.packets, counters.scans.scans,
                                    lcm_io::process_cpu_ns());
    s.scan_rate_hz = rates.scans_per_s;
    s.cpu_percent = rates.cpu_percent;
    s.track_status = heartbeat.status();
    {
      const std::lock_guard lock(mode_mutex);
      s.init_mode = init_mode;
    }
    if (listener) {
      const lcm_io::CommandCounters commands = listener->counters();
      s.commands_accepted = commands.accepted;
      s.commands_refused = commands.refused;
      s.last_command = commands.last_command;
      s.last_refusal = commands.last_refusal;
      s.commands_dropped =
          commands_queue_full.load(std::memory_order_relaxed) +
          (url.url->port != 0 ? service::udp_drops_on_port(url.url->port).value_or(0) : 0);
    }
    if (!status_publisher.publish(s)) spdlog::warn("LCM: status not published");
    // While no scan flows (no LiDAR) the tracker thread is idle: ping the watchdog from here
    // only then, so that a stuck tracker with data still gets the service restarted.
    if (session.state != driver::SessionState::streaming) notifier.watchdog_if_due(now);
    const std::string text = describe_device(session);
    if (text != last_status_text) {
      notifier.status(text);
      last_status_text = text;
    }
  }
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
