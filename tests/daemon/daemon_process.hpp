#pragma once
// For tests that run the real `uavtrack` program: a private network namespace the calling thread
// moves into (lo up, 224.0.0.0/4 routed to lo, so LCM's UDP multicast never leaves it), and child
// processes started in it with their output in a log file.

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace uavtrack::daemon_test {

inline int run_quietly(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str());
}

// True when this process may make network namespaces (root, with iproute2's ip).
inline bool can_make_namespaces() { return geteuid() == 0 && run_quietly("command -v ip") == 0; }

// Makes the namespace and moves the calling thread into it; the destructor moves the thread back
// and deletes the namespace. Processes forked meanwhile by this thread start inside it.
class PrivateNetns {
 public:
  explicit PrivateNetns(std::string name) : name_(std::move(name)) {
    run_quietly("ip netns del " + name_);  // a leftover of an interrupted run
    if (run_quietly("ip netns add " + name_) != 0 ||
        run_quietly("ip -n " + name_ + " link set lo up") != 0 ||
        run_quietly("ip -n " + name_ + " route add 224.0.0.0/4 dev lo") != 0)
      return;
    // The device's fixed ports (55000, 55501, 56000, 56001, 65000) lie in the default ephemeral
    // range (32768-60999): a socket of the emulator or the LCM link could take one first, and the
    // daemon's bind would fail. Ephemeral ports of the namespace come from below them.
    run_quietly("ip netns exec " + name_ +
                " sh -c 'echo 20000 29999 > /proc/sys/net/ipv4/ip_local_port_range'");
    original_ = ::open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC);
    const int fd = ::open(("/run/netns/" + name_).c_str(), O_RDONLY | O_CLOEXEC);
    if (original_ >= 0 && fd >= 0) entered_ = ::setns(fd, CLONE_NEWNET) == 0;
    if (fd >= 0) ::close(fd);
  }
  ~PrivateNetns() {
    if (entered_) (void)::setns(original_, CLONE_NEWNET);
    if (original_ >= 0) ::close(original_);
    run_quietly("ip netns del " + name_);
  }
  PrivateNetns(const PrivateNetns&) = delete;
  PrivateNetns& operator=(const PrivateNetns&) = delete;
  bool ok() const { return entered_; }

 private:
  std::string name_;
  int original_ = -1;
  bool entered_ = false;
};

// A child process running `argv` with stdout and stderr in `log_path`. The destructor kills it
// (SIGKILL) if it still runs.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, std::string log_path)
      : log_path_(std::move(log_path)) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      const int log = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (log >= 0) {
        ::dup2(log, 1);
        ::dup2(log, 2);
      }
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ~ChildProcess() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      (void)wait_exit(std::chrono::seconds(5));
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0 && !status_; }
  void signal(int sig) const {
    if (running()) ::kill(pid_, sig);
  }
  // The wait status once the process has exited within `limit`; nothing if it still runs.
  std::optional<int> wait_exit(std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (running()) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        status_ = status;
        break;
      }
      if (r < 0 || std::chrono::steady_clock::now() > end) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return status_;
  }
  std::string log() const {
    std::ifstream in(log_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string log_path_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Prints the children's logs when the scope is left by a failed REQUIRE (an exception).
class LogsOnFailure {
 public:
  explicit LogsOnFailure(std::vector<const ChildProcess*> children)
      : children_(std::move(children)), exceptions_(std::uncaught_exceptions()) {}
  ~LogsOnFailure() {
    if (std::uncaught_exceptions() > exceptions_) print();
  }
  LogsOnFailure(const LogsOnFailure&) = delete;
  LogsOnFailure& operator=(const LogsOnFailure&) = delete;
  void print() const {
    for (const ChildProcess* c : children_) std::cerr << "---- child log ----\n" << c->log();
  }

 private:
  std::vector<const ChildProcess*> children_;
  int exceptions_;
};

}  // namespace uavtrack::daemon_test
