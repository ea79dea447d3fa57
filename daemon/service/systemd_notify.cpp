#include "systemd_notify.hpp"

#include <systemd/sd-daemon.h>

#include <cstdlib>
#include <string>

#include "uavtrack/driver/on_demand_library.hpp"

namespace uavtrack::service {

namespace {

struct LibSystemdFunctions {
  decltype(&::sd_notify) notify;
  decltype(&::sd_watchdog_enabled) watchdog_enabled;
  std::string error;  // empty when libsystemd and both functions were found
};

// libsystemd, opened the first time a notifier runs under a service manager (thread-safe).
const LibSystemdFunctions& libsystemd() {
  static const LibSystemdFunctions functions = [] {
    static driver::OnDemandLibrary lib(UAVTRACK_LIBSYSTEMD_SONAME, "libsystemd0");
    LibSystemdFunctions f{};
    lib.bind(f.notify, "sd_notify");
    lib.bind(f.watchdog_enabled, "sd_watchdog_enabled");
    f.error = lib.error();
    return f;
  }();
  return functions;
}

}  // namespace

SystemdNotifier::SystemdNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  if (socket == nullptr || socket[0] == '\0') return;
  const LibSystemdFunctions& lib = libsystemd();
  if (!lib.error.empty()) {
    error_ = lib.error;
    return;
  }
  enabled_ = true;
  notify_ = lib.notify;
  std::uint64_t usec = 0;
  // unset_environment = 0: threads and children started later see the same settings.
  if (lib.watchdog_enabled(0, &usec) > 0) watchdog_ = std::chrono::microseconds(usec);
}

bool SystemdNotifier::send(std::string_view state) {
  if (!enabled_) return false;
  const std::string text(state);
  return notify_(0, text.c_str()) > 0;
}

bool SystemdNotifier::ready() { return send("READY=1"); }

namespace {
std::string one_line(std::string_view text) {
  std::string s(text);
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}
}  // namespace

bool SystemdNotifier::status(std::string_view text) { return send("STATUS=" + one_line(text)); }

bool SystemdNotifier::ready_with_status(std::string_view text) {
  return send("READY=1\nSTATUS=" + one_line(text));
}

bool SystemdNotifier::watchdog() { return send("WATCHDOG=1"); }

bool SystemdNotifier::stopping() { return send("STOPPING=1"); }

bool SystemdNotifier::watchdog_if_due(std::chrono::steady_clock::time_point now) {
  if (!enabled_ || watchdog_.count() <= 0) return false;
  const std::int64_t now_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count();
  const std::int64_t half_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(watchdog_).count() / 2;
  std::int64_t last = last_ping_ns_.load(std::memory_order_relaxed);
  if (last != 0 && now_ns - last < half_ns) return false;
  if (!last_ping_ns_.compare_exchange_strong(last, now_ns)) return false;  // another thread pinged
  return watchdog();
}

}  // namespace uavtrack::service
