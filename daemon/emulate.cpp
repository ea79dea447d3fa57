// uavtrack emulate: a Horizon emulator streaming a simulated flight (built in, or a suite's track)
// or a capture until SIGINT/SIGTERM.

#include <algorithm>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <string>

#include "driver_commands.hpp"
#include "uavtrack/driver/emulator/capture_packet_feed.hpp"
#include "uavtrack/driver/emulator/emulator.hpp"
#include "uavtrack/driver/protocol_constants.hpp"
#include "uavtrack/horizon/demo_suite.hpp"
#include "uavtrack/horizon/horizon_point_feed.hpp"

namespace uavtrack::daemon {

namespace {

driver::Millis millis(double seconds) {
  return driver::Millis(static_cast<long long>(seconds * 1000.0));
}

// The packets of a track of a simulation suite (see tools/horizon), or nullptr after saying why
// not. track_name "": the suite's first track.
std::shared_ptr<driver::emulator::PacketFeed> suite_feed(const horizon::SuiteLoad& load,
                                                         const std::string& source,
                                                         const std::string& track_name, bool loop) {
  if (!load.suite) {
    for (const auto& e : load.errors) std::fprintf(stderr, "uavtrack emulate: %s\n", e.c_str());
    return nullptr;
  }
  const auto& tracks = load.suite->tracks;
  const auto track = std::find_if(tracks.begin(), tracks.end(), [&](const auto& t) {
    return track_name.empty() || t.name == track_name;
  });
  if (track == tracks.end()) {
    std::fprintf(stderr, "uavtrack emulate: %s has no track named %s\n", source.c_str(),
                 track_name.c_str());
    return nullptr;
  }
  std::string error;
  auto points = horizon::HorizonPointFeed::make(*load.suite, *track, load.suite->seed, loop, error);
  if (!points) {
    std::fprintf(stderr, "uavtrack emulate: %s: %s\n", track->name.c_str(), error.c_str());
    return nullptr;
  }
  std::fprintf(stderr, "streaming simulated track %s of %s (%.1f s%s)\n", track->name.c_str(),
               source.c_str(), track->duration_s, loop ? ", looping" : "");
  return std::make_shared<driver::emulator::PointPacketFeed>(std::move(points));
}

// What was sent and what the faults did to it, one line.
std::string counts_text(const driver::emulator::EmulatorSnapshot& s) {
  char text[256];
  std::snprintf(text, sizeof text,
                "point packets %llu, lost %llu, reordered %llu, duplicated %llu, corrupted %llu, "
                "skipped %llu, imu %llu",
                static_cast<unsigned long long>(s.stats.point_packets),
                static_cast<unsigned long long>(s.faults.dropped),
                static_cast<unsigned long long>(s.faults.reordered),
                static_cast<unsigned long long>(s.faults.duplicated),
                static_cast<unsigned long long>(s.faults.corrupted),
                static_cast<unsigned long long>(s.stats.skipped_packets),
                static_cast<unsigned long long>(s.stats.imu_packets));
  return text;
}

}  // namespace

CLI::App* add_emulate_command(CLI::App& app, EmulateArgs& args) {
  CLI::App* cmd = app.add_subcommand("emulate",
                                     "A Livox Horizon emulator streaming a simulated quadrotor "
                                     "over open ground (loopback by default)");
  cmd->add_option("--broadcast-address", args.broadcast_address, "Where broadcasts go")
      ->capture_default_str();
  cmd->add_option("--broadcast-port", args.broadcast_port, "Host broadcast port")
      ->capture_default_str();
  cmd->add_option("--broadcast-interval", args.broadcast_interval_s, "Seconds between broadcasts")
      ->check(CLI::Range(0.01, 60.0))
      ->capture_default_str();
  cmd->add_option("--device-ip", args.device_ip, "Address the emulator binds to")
      ->capture_default_str();
  cmd->add_option("--cmd-port", args.cmd_port, "Device command port (0: ephemeral)")
      ->capture_default_str();
  cmd->add_option("--code", args.code, "Broadcast code (at most 15 characters)")
      ->check([](const std::string& s) {
        return s.size() <= 15 ? std::string() : std::string("at most 15 characters");
      })
      ->capture_default_str();
  const auto probability = CLI::Range(0.0, 1.0);
  cmd->add_option("--loss", args.loss, "Probability of losing a data packet")->check(probability);
  cmd->add_option("--reorder", args.reorder, "Probability of sending a data packet late")
      ->check(probability);
  cmd->add_option("--duplicate", args.duplicate, "Probability of sending a data packet twice")
      ->check(probability);
  cmd->add_option("--corrupt", args.corrupt, "Probability of changing a byte of a data packet")
      ->check(probability);
  cmd->add_option("--silence-at", args.silence_at_s, "Fall silent S seconds after start");
  cmd->add_option("--silence-for", args.silence_for_s, "Stay silent N seconds")
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--reboot-at", args.reboot_at_s, "Reboot S seconds after start");
  cmd->add_option("--reboot-duration", args.reboot_duration_s, "Seconds a reboot takes")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--host-timeout", args.host_timeout_s,
                  "Drop the host after this many seconds without a heartbeat")
      ->check(CLI::Range(0.05, 600.0))
      ->capture_default_str();
  cmd->add_option("--seed", args.seed, "Seed of the fault injector")->capture_default_str();
  cmd->add_flag("--allow-non-loopback", args.allow_non_loopback,
                "Also send to addresses outside 127.0.0.0/8");
  cmd->add_option("--capture", args.capture,
                  "Stream the point packets of this capture (pcap/pcapng, data port " +
                      std::to_string(driver::protocol::kHostDataPort) + ")");
  cmd->add_flag("--loop", args.loop, "With --capture or --suite: start again at its end");
  cmd->add_option("--suite", args.suite,
                  "Stream a track of this simulation suite (YAML), simulated as it is sent")
      ->check(CLI::ExistingFile)
      ->excludes("--capture");
  cmd->add_option("--track", args.track, "With --suite: the track (default: the first)")
      ->needs("--suite");
  return cmd;
}

int run_emulate(const EmulateArgs& args) {
  using namespace driver::emulator;
  const auto broadcast_ip = driver::parse_ipv4(args.broadcast_address);
  if (!broadcast_ip) {
    std::fprintf(stderr, "uavtrack emulate: bad --broadcast-address %s\n",
                 args.broadcast_address.c_str());
    return 2;
  }
  if (!args.allow_non_loopback && !driver::is_loopback(*broadcast_ip)) {
    std::fprintf(stderr,
                 "uavtrack emulate: %s is outside 127.0.0.0/8; pass --allow-non-loopback to "
                 "send there\n",
                 args.broadcast_address.c_str());
    return 2;
  }

  EmulatorConfig config;
  config.broadcast_code = args.code;
  config.broadcast_to = {*broadcast_ip, args.broadcast_port};
  config.broadcast_interval = millis(args.broadcast_interval_s);
  config.host_timeout = millis(args.host_timeout_s);
  config.reboot_duration = millis(args.reboot_duration_s);
  config.faults = {args.loss, args.reorder, args.duplicate, args.corrupt};
  config.seed = args.seed;
  if (args.silence_at_s >= 0.0) {
    config.silence_at = millis(args.silence_at_s);
    config.silence_for = millis(args.silence_for_s);
  }
  if (args.reboot_at_s >= 0.0) config.reboot_at = millis(args.reboot_at_s);

  EmulatorNetConfig net;
  net.device_ip = args.device_ip;
  net.cmd_port = args.cmd_port;
  net.allow_non_loopback = args.allow_non_loopback;

  std::shared_ptr<PacketFeed> feed;
  if (!args.suite.empty()) {
    feed = suite_feed(horizon::load_suite_file(args.suite), args.suite, args.track, args.loop);
    if (!feed) return 2;
  } else if (args.capture.empty()) {
    // A newcomer's first run: a quadrotor the default configuration finds and tracks, for ever.
    feed =
        suite_feed(horizon::load_suite_text(horizon::demo_suite_yaml(), horizon::kDemoSuiteSource),
                   horizon::kDemoSuiteSource, "", true);
    if (!feed) return 2;
  } else {
    auto from_capture =
        std::make_shared<CapturePacketFeed>(args.capture, driver::CaptureFilter{}, args.loop);
    if (!from_capture->ok()) {
      std::fprintf(stderr, "uavtrack emulate: %s\n", from_capture->error().c_str());
      return 2;
    }
    feed = from_capture;
  }

  try {
    Emulator emulator(config, feed, net);
    emulator.start();
    const auto cmd = emulator.command_endpoint();
    std::fprintf(stderr, "emulating Horizon %s at %s, broadcasting to %s:%u; Ctrl-C to stop\n",
                 args.code.c_str(), driver::to_string(cmd).c_str(), args.broadcast_address.c_str(),
                 static_cast<unsigned>(args.broadcast_port));

    boost::asio::io_context io;
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&io](const boost::system::error_code&, int) { io.stop(); });
    boost::asio::steady_timer timer(io);
    bool was_connected = false;
    int ticks = 0;
    std::function<void()> report = [&] {
      timer.expires_after(std::chrono::seconds(1));
      timer.async_wait([&](const boost::system::error_code& ec) {
        if (ec) return;
        const auto s = emulator.snapshot();
        if (s.connected != was_connected) {
          was_connected = s.connected;
          if (s.connected) {
            std::fprintf(stderr, "host %s connected\n", driver::to_string(s.host_data.ip).c_str());
          } else {
            std::fprintf(stderr, "no host: broadcasting\n");
          }
        }
        if (++ticks % 5 != 0) {
          report();
          return;
        }
        std::fprintf(stderr, "%s%s%s\n", counts_text(s).c_str(), s.silent ? ", silent" : "",
                     s.rebooting ? ", rebooting" : "");
        report();
      });
    };
    report();
    io.run();
    emulator.stop();
    // The faults as sent, for whoever checks what the host made of them.
    std::fprintf(stderr, "emulator stopped: %s\n", counts_text(emulator.snapshot()).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uavtrack emulate: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace uavtrack::daemon
