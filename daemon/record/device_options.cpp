#include "device_options.hpp"

namespace uavtrack::live {

void add_device_options(CLI::App& cmd, DeviceArgs& a) {
  cmd.add_option("--code", a.code, "Broadcast code of the device (default: the first heard)");
  cmd.add_option("--device-ip", a.device_ip, "Only the device at this address");
  cmd.add_option("--host-ip", a.host_ip, "Host address announced to the device");
  cmd.add_option("--bind", a.bind, "Local address of the sockets")->capture_default_str();
  cmd.add_option("--broadcast-port", a.broadcast_port, "Port the device broadcasts to")
      ->capture_default_str();
  cmd.add_option("--cmd-port", a.cmd_port, "Local command port (0: any)")->capture_default_str();
  cmd.add_option("--data-port", a.data_port, "Local data port (0: any)")->capture_default_str();
  cmd.add_option("--lost-after", a.lost_after_s, "Seconds without data before the device is lost")
      ->check(CLI::Range(0.05, 600.0))
      ->capture_default_str();
}

std::optional<driver::DeviceSessionConfig> session_config(const DeviceArgs& a, std::string& error) {
  driver::DeviceSessionConfig c;
  c.session.broadcast_code = a.code;
  if (!a.device_ip.empty()) {
    c.session.device_ip = driver::parse_ipv4(a.device_ip);
    if (!c.session.device_ip) {
      error = "--device-ip " + a.device_ip + ": expected a dotted IPv4 address";
      return std::nullopt;
    }
  }
  if (!a.host_ip.empty()) {
    c.session.host_ip = driver::parse_ipv4(a.host_ip);
    if (!c.session.host_ip) {
      error = "--host-ip " + a.host_ip + ": expected a dotted IPv4 address";
      return std::nullopt;
    }
  }
  if (!driver::parse_ipv4(a.bind)) {
    error = "--bind " + a.bind + ": expected a dotted IPv4 address";
    return std::nullopt;
  }
  c.broadcast_bind = a.bind;
  c.host_bind = a.bind;
  c.broadcast_port = a.broadcast_port;
  c.cmd_port = a.cmd_port;
  c.data_port = a.data_port;
  c.session.data_timeout = driver::Millis(static_cast<long long>(a.lost_after_s * 1000.0));
  return c;
}

}  // namespace uavtrack::live
