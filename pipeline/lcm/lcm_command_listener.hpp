#pragma once
// Receives track_command_t on its own thread, checks each one (parse_command) and hands the
// accepted ones to a callback; refused and undecodable ones are counted, with the last reason.

#include <atomic>
#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <mutex>
#include <span>
#include <string>
#include <thread>

#include "command_parser.hpp"

namespace uavtrack::lcm_io {

struct CommandCounters {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  std::uint64_t refused = 0;  // undecodable messages included
  std::string last_command;   // the last command seen, accepted or refused
  std::string last_refusal;   // "" until one is refused
};

class LcmCommandListener {
 public:
  using Callback = std::function<void(const Command&)>;
  using RefusalCallback = std::function<void(const std::string& reason)>;

  // Subscribes to `channel` on `lcm` (which must outlive the listener). Nothing is received
  // before start(). on_command runs on the listener's thread.
  LcmCommandListener(lcm::LCM& lcm, std::string channel, CommandLimits limits, Callback on_command,
                     RefusalCallback on_refusal = {});
  ~LcmCommandListener();
  LcmCommandListener(const LcmCommandListener&) = delete;
  LcmCommandListener& operator=(const LcmCommandListener&) = delete;

  // Starts the thread that waits for messages (handleTimeout). Idempotent. The LCM instance
  // must be handled by no other thread.
  void start();
  // Stops and joins the thread within one poll period. Idempotent.
  void stop();

  // Handles whatever is waiting, for up to timeout_ms, on the caller's thread (tests, or a
  // daemon that polls LCM itself). Returns what handleTimeout returned.
  int poll(int timeout_ms);

  CommandCounters counters() const;
  const std::string& channel() const { return channel_; }

 private:
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void handle(std::span<const std::uint8_t> bytes);
  void count(bool accepted, const std::string& seen, const std::string& refusal);
  void run();

  lcm::LCM& lcm_;
  std::string channel_;
  CommandLimits limits_;
  Callback on_command_;
  RefusalCallback on_refusal_;
  lcm::Subscription* subscription_ = nullptr;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  mutable std::mutex mutex_;
  CommandCounters counters_;
};

}  // namespace uavtrack::lcm_io
