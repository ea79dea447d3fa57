#pragma once
// The Horizon emulator on real UDP sockets: EmulatorLogic driven by Boost.Asio on a thread of
// its own. The command socket (device_ip:cmd_port) receives commands and sends ACKs, broadcasts
// and pushes; a second socket on device_ip sends point and IMU packets. A 1 ms timer sends the
// packets due since the previous tick in one batch.
//
// By default it sends only to 127.0.0.0/8: datagrams to any other address are dropped and
// counted (blocked_sends) unless allow_non_loopback is set.

#include <cstdint>
#include <memory>
#include <string>

#include "uavtrack/driver/emulator/emulator_logic.hpp"

namespace uavtrack::driver::emulator {

struct EmulatorNetConfig {
  std::string device_ip = "127.0.0.1";                // the sockets bind here: the device's address
  std::uint16_t cmd_port = protocol::kDeviceCmdPort;  // 0: an ephemeral port
  Millis tick{1};
  bool allow_non_loopback = false;
};

class Emulator {
 public:
  // Binds the sockets (std::system_error on failure). A null feed sends no point packets.
  Emulator(EmulatorConfig config, std::shared_ptr<PacketFeed> feed, EmulatorNetConfig net = {});
  ~Emulator();
  Emulator(const Emulator&) = delete;
  Emulator& operator=(const Emulator&) = delete;

  void start();  // idempotent
  void stop();   // idempotent

  // Faults on request; thread-safe.
  void silence(Millis duration);
  void reboot();
  void set_faults(const FaultConfig& faults);
  void set_status_word(std::uint32_t word);

  [[nodiscard]] EmulatorSnapshot snapshot() const;
  [[nodiscard]] Endpoint command_endpoint() const;  // where hosts send commands
  [[nodiscard]] std::uint64_t blocked_sends() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavtrack::driver::emulator
