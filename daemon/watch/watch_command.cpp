#include "watch_command.hpp"

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>

#include "command_config.hpp"
#include "lcm_url.hpp"
#include "watch_view.hpp"

namespace uavtrack::watch {

namespace {

struct WatchArgs {
  config::CommandConfigArgs config;
  double seconds = 0.0;  // 0: until Ctrl-C
  double period_s = 1.0;
};

volatile sig_atomic_t g_stop = 0;
void request_stop(int) { g_stop = 1; }

// Decodes what arrives on the two channels into the view. The messages come from the network:
// one that does not decode is counted, never trusted.
class Receiver {
 public:
  explicit Receiver(WatchView& view) : view_(view) {}

  void on_state(const lcm::ReceiveBuffer* buffer, const std::string& /*channel*/) {
    uavtrack::track_state_t s;
    if (decode(buffer, s)) view_.on_state(s);
  }
  void on_status(const lcm::ReceiveBuffer* buffer, const std::string& /*channel*/) {
    uavtrack::tracker_status_t s;
    if (decode(buffer, s)) view_.on_status(s);
  }

 private:
  template <typename Message>
  bool decode(const lcm::ReceiveBuffer* buffer, Message& out) {
    bool ok = false;
    try {  // lcm-gen's decoders throw on some malformed strings and arrays
      ok = buffer->data_size <= 0x7FFFFFFF &&
           out.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) >= 0;
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok) view_.on_undecodable();
    return ok;
  }
  WatchView& view_;
};

int run(const WatchArgs& args) {
  const config::LoadResult loaded = config::load_command_config(args.config);
  if (!loaded.ok()) {
    std::fprintf(stderr, "uavtrack watch: %s\n", loaded.describe().c_str());
    return 2;
  }
  const config::LcmSettings& c = loaded.config.lcm;
  lcm::LCM lcm(c.url);
  if (!config::parse_lcm_url(c.url).url || !lcm.good()) {
    std::fprintf(stderr,
                 "uavtrack watch: cannot open LCM %s (for udpm, the host needs a multicast "
                 "route: ip route add 224.0.0.0/4 dev lo)\n",
                 c.url.c_str());
    return 1;
  }
  WatchView view;
  Receiver receiver(view);
  lcm.subscribe(c.state_channel, &Receiver::on_state, &receiver)->setQueueCapacity(1000);
  lcm.subscribe(c.status_channel, &Receiver::on_status, &receiver);
  std::fprintf(stderr, "watching %s and %s on %s; Ctrl-C to stop\n", c.state_channel.c_str(),
               c.status_channel.c_str(), c.url.c_str());

  struct sigaction action {};
  action.sa_handler = request_stop;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto period = std::chrono::duration<double>(args.period_s);
  auto next_line = start + std::chrono::duration_cast<Clock::duration>(period);
  const auto end = start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(args.seconds));
  while (!g_stop) {
    const auto now = Clock::now();
    if (args.seconds > 0.0 && now >= end) break;
    if (now >= next_line) {
      const double elapsed = std::chrono::duration<double>(now - start).count();
      std::printf("%s\n", view.take_line(elapsed, args.period_s).c_str());
      std::fflush(stdout);
      next_line += std::chrono::duration_cast<Clock::duration>(period);
      continue;
    }
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next_line - now);
    if (lcm.handleTimeout(static_cast<int>(wait.count()) + 1) < 0) {
      std::fprintf(stderr, "uavtrack watch: LCM stopped receiving\n");
      return 1;
    }
  }
  if (view.states_total() == 0 && view.statuses_total() == 0) {
    std::fprintf(stderr,
                 "uavtrack watch: nothing received; is `uavtrack run` running with the same "
                 "lcm.url, and is 224.0.0.0/4 routed on this host?\n");
    return 3;
  }
  return 0;
}

}  // namespace

void add_watch_command(CLI::App& app) {
  auto args = std::make_shared<WatchArgs>();
  CLI::App* c = app.add_subcommand(
      "watch", "The daemon's state and status over LCM, one line per second in the terminal");
  config::add_command_config_options(*c, args->config, "lcm.url and the channels listened to");
  c->add_option("--seconds", args->seconds, "Stop after this long (0: at Ctrl-C)")
      ->check(CLI::Range(0.0, 1e7))
      ->capture_default_str();
  c->add_option("--period", args->period_s, "Seconds per line")
      ->check(CLI::Range(0.05, 3600.0))
      ->capture_default_str();
  c->footer(
      "Exit code 3 when nothing was received (no daemon on the same lcm.url), 1 when LCM cannot "
      "open (no multicast route: ip route add 224.0.0.0/4 dev lo).");
  c->callback([args] {
    const int code = run(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace uavtrack::watch
