#include "status_loop.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "udp_sockets.hpp"

namespace uavtrack::run {

namespace {

lcm_io::StatusSnapshot status_report(const DaemonParts& d, const driver::SessionSnapshot& session,
                                     std::chrono::nanoseconds uptime, lcm_io::RateMeter& meter) {
  const pipeline::PipelineCounters counters = d.pipe.counters();
  lcm_io::StatusSnapshot s;
  s.wall_time_us = live::realtime_ns() / 1000;
  s.uptime_ns = uptime.count();
  lcm_io::fill_from_pipeline(counters, d.cfg.ring_blocks, s);
  lcm_io::fill_from_session(session, s);
  const auto rates = meter.update(s.uptime_ns, counters.decoder.packets, counters.scans.scans,
                                  lcm_io::process_cpu_ns());
  s.scan_rate_hz = rates.scans_per_s;
  s.cpu_percent = rates.cpu_percent;
  s.track_status = d.heartbeat.status();
  s.init_mode = d.commands.init_mode();
  if (d.listener) {
    const lcm_io::CommandCounters commands = d.listener->counters();
    s.commands_accepted = commands.accepted;
    s.commands_refused = commands.refused;
    s.last_command = commands.last_command;
    s.last_refusal = commands.last_refusal;
    s.commands_dropped =
        d.commands.queue_full() +
        (d.command_port != 0 ? service::udp_drops_on_port(d.command_port).value_or(0) : 0);
  }
  return s;
}

}  // namespace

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

void run_status_loop(const DaemonParts& d, const sigset_t& signals,
                     lcm_io::LcmStatusPublisher& publisher, service::SystemdNotifier& notifier) {
  const auto started = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(d.cfg.lcm.status_period_s));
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
      return;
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

    const driver::SessionSnapshot session = d.ingest.snapshot();
    if (!publisher.publish(status_report(d, session, now - started, meter)))
      spdlog::warn("LCM: status not published");
    // While no scan flows (no LiDAR) the tracker thread is idle: ping the watchdog from here
    // only then, so that a stuck tracker with data still gets the service restarted.
    if (session.state != driver::SessionState::streaming) notifier.watchdog_if_due(now);
    const std::string text = describe_device(session);
    if (text != last_status_text) {
      notifier.status(text);
      last_status_text = text;
    }
  }
}

}  // namespace uavtrack::run
