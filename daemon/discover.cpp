// uavtrack discover: lists the Livox devices that broadcast within a timeout.

#include <chrono>
#include <cstdio>
#include <exception>

#include "driver_commands.hpp"
#include "uavtrack/driver/discovery.hpp"
#include "uavtrack/driver/session_logic.hpp"

namespace uavtrack::daemon {

CLI::App* add_discover_command(CLI::App& app, DiscoverArgs& args) {
  CLI::App* cmd = app.add_subcommand("discover", "List the Livox devices heard within a timeout");
  cmd->add_option("--port", args.port, "Broadcast port to listen on")->capture_default_str();
  cmd->add_option("--bind", args.bind, "Address to listen on (0.0.0.0: every interface)")
      ->capture_default_str();
  cmd->add_option("--timeout", args.timeout_s, "Seconds to listen")
      ->check(CLI::Range(0.05, 3600.0))
      ->capture_default_str();
  return cmd;
}

int run_discover(const DiscoverArgs& args) {
  driver::DiscoveryOptions options;
  options.bind = args.bind;
  options.port = args.port;
  std::vector<driver::DiscoveredDevice> devices;
  try {
    devices = driver::discover(
        options, std::chrono::milliseconds(static_cast<long long>(args.timeout_s * 1000.0)));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uavtrack discover: %s\n", e.what());
    return 1;
  }
  if (devices.empty()) {
    std::fprintf(stderr, "no Livox device heard on %s:%u within %.1f s\n", args.bind.c_str(),
                 static_cast<unsigned>(args.port), args.timeout_s);
    return 0;
  }
  std::printf("%-16s %-8s %s\n", "broadcast code", "type", "ip");
  for (const auto& d : devices) {
    std::printf("%-16s %-8s %s\n", d.broadcast_code.c_str(),
                std::string(driver::to_string(d.type)).c_str(),
                driver::to_string(d.from.ip).c_str());
  }
  return 0;
}

}  // namespace uavtrack::daemon
