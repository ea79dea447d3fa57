// Signals to `uavtrack run`, as systemd and an operator send them: SIGHUP changes nothing but a
// log line (the status report and the watchdog keep their period), SIGUSR1, SIGUSR2 and SIGPIPE do
// not stop it, and SIGTERM stops it cleanly, also as soon as it has started. The watchdog pings
// go to a notification socket the test makes, as systemd's would.

#include <sys/socket.h>
#include <sys/un.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <optional>

#include "daemon_lcm_link.hpp"
#include "daemon_process.hpp"
#include "daemon_test_config.hpp"
#include "temp_dir.hpp"

using namespace uavtrack;
using namespace std::chrono_literals;
using daemon_test::ChildProcess;
using daemon_test::DaemonLcmLink;
using Clock = std::chrono::steady_clock;

namespace {

// The service manager's end of sd_notify: a datagram socket whose path goes in NOTIFY_SOCKET.
class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : fd_(::socket(AF_UNIX, SOCK_DGRAM, 0)) {
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    path.copy(a.sun_path, sizeof a.sun_path - 1);
    ok_ = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  }
  ~NotifySocket() { ::close(fd_); }
  bool ok() const { return ok_; }
  // Every message waiting, with the time it was read.
  void drain() {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n <= 0) return;
      if (std::string(buf, static_cast<std::size_t>(n)).find("WATCHDOG=1") != std::string::npos)
        pings.push_back(Clock::now());
    }
  }
  std::vector<Clock::time_point> pings;

 private:
  int fd_;
  bool ok_ = false;
};

std::string config_file(const TempDir& dir) {
  const std::string path = dir.file("uavtrack.yaml");
  std::ofstream(path) << daemon_test::position_start_config({10.0, 0.0, 1.0});
  return path;
}

}  // namespace

TEST_CASE("five SIGHUPs in 2.5 s: the status stays at 1 Hz and the watchdog keeps its period") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  TempDir dir("daemon-sighup");
  const daemon_test::PrivateNetns ns("uavtrack-sighup-" + std::to_string(getpid()));
  REQUIRE(ns.ok());
  DaemonLcmLink link(daemon_test::kLcmUrl);
  REQUIRE(link.good());
  NotifySocket notify(dir.file("notify"));
  REQUIRE(notify.ok());
  // A watchdog of 1 s: a ping is due every 0.5 s; without a LiDAR the status loop sends it.
  ::setenv("NOTIFY_SOCKET", dir.file("notify").c_str(), 1);
  ::setenv("WATCHDOG_USEC", "1000000", 1);
  ChildProcess daemon({UAVTRACK_BINARY, "run", "--config", config_file(dir)}, dir.file("run.log"));
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  const daemon_test::LogsOnFailure logs({&daemon});
  REQUIRE(link.pump_until([&] { return link.statuses.size() >= 2; }, 5s));
  notify.drain();
  const std::size_t from = link.statuses.size() - 1;
  const std::size_t pings_from = notify.pings.size();
  for (int i = 0; i < 5; ++i) {
    daemon.signal(SIGHUP);
    link.pump_for(500ms);
    notify.drain();
  }
  for (int i = 0; i < 4; ++i) {
    link.pump_for(500ms);
    notify.drain();
  }
  REQUIRE(daemon.running());
  REQUIRE(link.statuses.size() >= from + 4);
  for (std::size_t i = from + 1; i < link.statuses.size(); ++i) {
    const double dt =
        1e-9 * static_cast<double>(link.statuses[i].uptime_ns - link.statuses[i - 1].uptime_ns);
    CHECK(dt == Approx(1.0).epsilon(0.2));
    CHECK(link.statuses[i].sequence == link.statuses[i - 1].sequence + 1);
  }
  REQUIRE(notify.pings.size() >= pings_from + 4);
  for (std::size_t i = pings_from + 1; i < notify.pings.size(); ++i) {
    const double gap = std::chrono::duration<double>(notify.pings[i] - notify.pings[i - 1]).count();
    CHECK(gap < 1.2);
  }
  const std::string log = daemon.log();
  std::size_t hups = 0;
  for (std::size_t at = log.find("SIGHUP"); at != std::string::npos;
       at = log.find("SIGHUP", at + 1))
    ++hups;
  CHECK(hups == 5);
  daemon.signal(SIGTERM);
  const auto status = daemon.wait_exit(3s);
  REQUIRE(status.has_value());
  CHECK(WIFEXITED(*status));
  CHECK(WEXITSTATUS(*status) == 0);
}

TEST_CASE("SIGUSR1, SIGUSR2 and SIGPIPE leave the daemon running, SIGTERM stops it at any time") {
  if (!daemon_test::can_make_namespaces()) {
    WARN("skipped: needs root and iproute2's ip to make a network namespace");
    return;
  }
  TempDir dir("daemon-signals");
  const daemon_test::PrivateNetns ns("uavtrack-signals-" + std::to_string(getpid()));
  REQUIRE(ns.ok());
  DaemonLcmLink link(daemon_test::kLcmUrl);
  REQUIRE(link.good());
  const std::string config = config_file(dir);
  {
    ChildProcess daemon({UAVTRACK_BINARY, "run", "--config", config}, dir.file("run.log"));
    const daemon_test::LogsOnFailure logs({&daemon});
    REQUIRE(link.pump_until([&] { return link.statuses.size() >= 1; }, 5s));
    for (const int sig : {SIGUSR1, SIGUSR2, SIGPIPE}) daemon.signal(sig);
    const std::size_t seen = link.statuses.size();
    REQUIRE(link.pump_until([&] { return link.statuses.size() >= seen + 2; }, 4s));
    CHECK(daemon.running());
    CHECK_THAT(daemon.log(),
               Catch::Contains("SIGUSR1 ignored") && Catch::Contains("SIGUSR2 ignored"));
    daemon.signal(SIGTERM);
    const auto status = daemon.wait_exit(3s);
    REQUIRE(status.has_value());
    CHECK(WIFEXITED(*status));
    CHECK(WEXITSTATUS(*status) == 0);
  }
  // SIGTERM as soon as the process has blocked it (its mask in /proc, polled): while it starts up,
  // with one thread only, and the exit is still clean once the main loop takes the signal. A poll
  // descheduled on a busy machine may first see the mask after a thread has started: such an
  // attempt still checks the exit, and attempts (three at least) go on until one saw one thread.
  bool seen_single_thread = false;
  for (int attempt = 0; attempt < 10 && (attempt < 3 || !seen_single_thread); ++attempt) {
    ChildProcess daemon({UAVTRACK_BINARY, "run", "--config", config}, dir.file("early.log"));
    std::optional<int> threads;
    for (const auto end = Clock::now() + 5s; !threads && Clock::now() < end;) {
      std::ifstream in("/proc/" + std::to_string(daemon.pid()) + "/status");
      std::string line;
      bool blocked = false;
      int count = 0;
      while (std::getline(in, line)) {
        if (line.rfind("SigBlk:", 0) == 0)
          blocked = (std::stoull(line.substr(7), nullptr, 16) >> (SIGTERM - 1) & 1) != 0;
        if (line.rfind("Threads:", 0) == 0) count = std::stoi(line.substr(8));
      }
      if (blocked) threads = count;
    }
    REQUIRE(threads.has_value());
    daemon.signal(SIGTERM);
    seen_single_thread = seen_single_thread || *threads == 1;
    const auto status = daemon.wait_exit(5s);
    INFO("log:\n" << daemon.log());
    REQUIRE(status.has_value());
    CHECK(WIFEXITED(*status));
    CHECK(WEXITSTATUS(*status) == 0);
  }
  CHECK(seen_single_thread);  // the mask came before any thread
}
