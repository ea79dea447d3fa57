#pragma once
// The service manager's notification protocol (sd_notify): READY when the pipeline is up,
// STATUS lines while it waits, WATCHDOG pings, STOPPING. Outside systemd (no NOTIFY_SOCKET)
// every call does nothing and reports false; libsystemd is opened only under a service manager.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace uavtrack::service {

class SystemdNotifier {
 public:
  // Reads NOTIFY_SOCKET and the watchdog settings (sd_watchdog_enabled) of this process.
  SystemdNotifier();

  // True when a service manager listens (Type=notify) and libsystemd was there to tell it.
  bool enabled() const { return enabled_; }
  // Why a service manager listens but is not told (libsystemd missing); empty otherwise.
  const std::string& error() const { return error_; }
  // The watchdog period systemd expects pings within (WatchdogSec); zero when none.
  std::chrono::microseconds watchdog_interval() const { return watchdog_; }

  bool ready();                        // READY=1
  bool status(std::string_view text);  // STATUS=text (one line; newlines become spaces)
  bool ready_with_status(std::string_view text);
  bool watchdog();  // WATCHDOG=1
  bool stopping();  // STOPPING=1

  // Sends WATCHDOG=1 when half the watchdog interval has passed since the last ping sent
  // through this call; cheap enough to call every scan. now: monotonic time. Thread-safe.
  bool watchdog_if_due(std::chrono::steady_clock::time_point now);

 private:
  bool send(std::string_view state);

  bool enabled_ = false;
  int (*notify_)(int, const char*) = nullptr;  // sd_notify
  std::string error_;
  std::chrono::microseconds watchdog_{0};
  std::atomic<std::int64_t> last_ping_ns_{0};
};

}  // namespace uavtrack::service
