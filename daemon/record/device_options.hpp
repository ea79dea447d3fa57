#pragma once
// Command-line options that say which device to talk to and how, shared by `record` and `run`.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "uavtrack/driver/device_session.hpp"

namespace uavtrack::live {

struct DeviceArgs {
  std::string code;       // broadcast code; empty: the first device heard
  std::string device_ip;  // only this device address
  std::string host_ip;    // announced in the handshake; empty: towards the device
  std::string bind = "0.0.0.0";
  std::uint16_t broadcast_port = driver::protocol::kHostBroadcastPort;
  std::uint16_t cmd_port = driver::protocol::kHostCmdPort;
  std::uint16_t data_port = driver::protocol::kHostDataPort;
  double lost_after_s = 1.0;  // no data this long while streaming: lost
};

void add_device_options(CLI::App& cmd, DeviceArgs& args);
// The session configuration, or an error naming the option and the expected form.
std::optional<driver::DeviceSessionConfig> session_config(const DeviceArgs& args,
                                                          std::string& error);

}  // namespace uavtrack::live
