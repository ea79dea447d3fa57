// SystemdNotifier against a notification socket of the test's own, as systemd would provide it.

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <string>

#include "systemd_notify.hpp"

using uavtrack::service::SystemdNotifier;

namespace {

class NotifySocket {
 public:
  NotifySocket() {
    path_ = "/tmp/uavtrack-notify-" + std::to_string(getpid());
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    path_.copy(addr.sun_path, sizeof addr.sun_path - 1);
    REQUIRE(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
    timeval tv{1, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~NotifySocket() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  std::string receive() {
    char buf[512];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  }
  bool nothing_waiting() {
    char buf[16];
    return ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT) < 0;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace

TEST_CASE("outside systemd the notifier does nothing") {
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  SystemdNotifier n;
  CHECK_FALSE(n.enabled());
  CHECK(n.error().empty());
  CHECK(n.watchdog_interval().count() == 0);
  CHECK_FALSE(n.ready());
  CHECK_FALSE(n.watchdog_if_due(std::chrono::steady_clock::now()));
}

TEST_CASE("READY, STATUS, WATCHDOG and STOPPING reach the notification socket") {
  NotifySocket sock;
  ::setenv("NOTIFY_SOCKET", sock.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "2000000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  SystemdNotifier n;
  CHECK(n.enabled());
  CHECK(n.error().empty());  // libsystemd, opened on demand, was found
  CHECK(n.watchdog_interval() == std::chrono::seconds(2));

  CHECK(n.status("waiting for the LiDAR\n(searching)"));
  CHECK(sock.receive() == "STATUS=waiting for the LiDAR (searching)");
  CHECK(n.ready());
  CHECK(sock.receive() == "READY=1");
  CHECK(n.ready_with_status("tracking"));
  CHECK(sock.receive() == "READY=1\nSTATUS=tracking");

  // Pings at most every half interval.
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(n.watchdog_if_due(t0));
  CHECK(sock.receive() == "WATCHDOG=1");
  CHECK_FALSE(n.watchdog_if_due(t0 + std::chrono::milliseconds(900)));
  CHECK(sock.nothing_waiting());
  CHECK(n.watchdog_if_due(t0 + std::chrono::milliseconds(1001)));
  CHECK(sock.receive() == "WATCHDOG=1");

  CHECK(n.stopping());
  CHECK(sock.receive() == "STOPPING=1");
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  ::unsetenv("WATCHDOG_PID");
}

TEST_CASE("a watchdog meant for another process is not ours") {
  NotifySocket sock;
  ::setenv("NOTIFY_SOCKET", sock.path().c_str(), 1);
  ::setenv("WATCHDOG_USEC", "2000000", 1);
  ::setenv("WATCHDOG_PID", "1", 1);
  SystemdNotifier n;
  CHECK(n.enabled());
  CHECK(n.watchdog_interval().count() == 0);
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  ::unsetenv("WATCHDOG_PID");
}
