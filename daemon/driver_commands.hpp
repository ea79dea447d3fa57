#pragma once
// The `discover` and `emulate` subcommands of the uavtrack program.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "uavtrack/driver/protocol_constants.hpp"

namespace uavtrack::daemon {

struct DiscoverArgs {
  std::string bind = "127.0.0.1";
  std::uint16_t port = driver::protocol::kHostBroadcastPort;
  double timeout_s = 2.0;
};
CLI::App* add_discover_command(CLI::App& app, DiscoverArgs& args);
int run_discover(const DiscoverArgs& args);

struct EmulateArgs {
  std::string broadcast_address = "127.0.0.1";
  std::uint16_t broadcast_port = driver::protocol::kHostBroadcastPort;
  double broadcast_interval_s = 1.0;
  std::string device_ip = "127.0.0.1";
  std::uint16_t cmd_port = driver::protocol::kDeviceCmdPort;
  std::string code = "EMU0HORIZON0001";
  double loss = 0.0;
  double reorder = 0.0;
  double duplicate = 0.0;
  double corrupt = 0.0;
  double silence_at_s = -1.0;
  double silence_for_s = 0.0;
  double reboot_at_s = -1.0;
  double reboot_duration_s = 1.0;
  double host_timeout_s = 3.0;
  std::uint64_t seed = 1;
  bool allow_non_loopback = false;
  std::string capture;  // stream this capture's point packets instead of the built-in flight
  bool loop = false;
  std::string suite;  // stream a simulated track of this suite file instead
  std::string track;  // with suite: the track's name ("": the first)
};
CLI::App* add_emulate_command(CLI::App& app, EmulateArgs& args);
int run_emulate(const EmulateArgs& args);

}  // namespace uavtrack::daemon
